# The study workflow/Snakefile runs. These defaults are `ssaobench reproduce
# --quick`: every method at 16, 24 and 32 samples over the default
# workload's built-in scenes at 256 x 256 (first view), and mittring at 128
# for the paper's Table 2. Edit this file, or pass another with
# --configfile (workflow/config-full.yaml: the paper over all scenes).

# Binaries, relative to the repository root or absolute. `renderer` runs the
# render jobs (on a GPU node: the renderer-only build, see README.md).
ssaobench: build/bench/ssaobench
renderer: build/bench/ssaobench
gl: auto

# The merged sweep folder (sweep.csv, analysis/, report.html), the shard
# folders, and the reference cache every job shares (empty: WORK/cache). On a
# cluster all three must be on a file system every node sees.
out: out/workflow
work: out/workflow-shards
cache: ""

# Options of every sweep, as `ssaobench sweep` takes them (KEY: VALUE for
# --KEY VALUE; lists are comma-joined). `builtin` in scenes: the built-ins of
# the default workload. Any other sweep option may be added (seeds,
# radius-scale, accumulate, oracles, thickness, normal, param, tuned, ...).
common:
  scenes: [builtin]
  views: 1
  seeds: 1
  radius-scale: [1]
  width: 256
  height: 256
  ref-rays: 256
  limit-samples: 1024
  frames: 3
  keep-maps: report

# The sweeps, one after another into the merged folder (a later sweep adds
# rows; the oracles are the first sweep's).
sweeps:
  - methods: [all]
    samples: [16, 24, 32]
  - methods: [mittring]
    samples: [128]
    oracles: [none]

# The report's figures' sample count (the paper's 24).
report_samples: 24

# Per rule: the cores each job takes and, on Slurm (workflow/profiles/slurm),
# its partition, memory (MB), minutes and extra sbatch flags (the GPU of the
# render jobs). A local run uses the cores only.
resources:
  reference: {slurm_partition: cpu, cpus_per_task: 16, mem_mb: 16000, runtime: 120}
  oracle: {slurm_partition: cpu, cpus_per_task: 16, mem_mb: 16000, runtime: 240}
  render: {slurm_partition: gpu, slurm_extra: "--gres=gpu:1", gpu: 1, cpus_per_task: 4, mem_mb: 8000, runtime: 60}
  score: {slurm_partition: cpu, cpus_per_task: 4, mem_mb: 8000, runtime: 30}
  merge: {slurm_partition: cpu, cpus_per_task: 1, mem_mb: 4000, runtime: 30}
  analyze: {slurm_partition: cpu, cpus_per_task: 16, mem_mb: 16000, runtime: 60}
