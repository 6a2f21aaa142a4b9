# The paper over every scene: `ssaobench reproduce` (the built-ins and the
# shared scenes' cards, each at its own resolution, every view, 16 to 256
# samples) with 1024-ray references. On Slurm: `snakemake --profile
# workflow/profiles/slurm --configfile workflow/config-full.yaml`.
ssaobench: build/bench/ssaobench
renderer: build/bench/ssaobench
gl: auto
out: out/workflow-full
work: out/workflow-full-shards
cache: ""

common:
  scenes: [builtin, sibenik, sponza-dabrovic, living-room, cornell-box, bunny, dragon, buddha, lucy,
           lost-empire, scrub-pine, sports-car, mori-knob]
  views: 8
  width: null  # each card's resolution (a --configfile extends config.yaml: null drops a key)
  height: null
  seeds: 1
  radius-scale: [1]
  ref-rays: 1024
  limit-samples: 1024
  frames: 5
  keep-maps: report

sweeps:
  - methods: [all]
    samples: [16, 24, 32, 64, 128, 256]
  - methods: [mittring]
    samples: [128]
    oracles: [none]

report_samples: 24

resources:
  reference: {slurm_partition: cpu, cpus_per_task: 32, mem_mb: 32000, runtime: 240}
  oracle: {slurm_partition: cpu, cpus_per_task: 32, mem_mb: 32000, runtime: 480}
  render: {slurm_partition: gpu, slurm_extra: "--gres=gpu:1", gpu: 1, cpus_per_task: 4, mem_mb: 16000, runtime: 120}
  score: {slurm_partition: cpu, cpus_per_task: 4, mem_mb: 16000, runtime: 60}
  merge: {slurm_partition: cpu, cpus_per_task: 1, mem_mb: 8000, runtime: 60}
  analyze: {slurm_partition: cpu, cpus_per_task: 16, mem_mb: 32000, runtime: 120}
