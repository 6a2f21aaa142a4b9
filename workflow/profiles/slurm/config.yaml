# Snakemake 7's own Slurm executor: `snakemake --profile workflow/profiles/slurm
# --configfile workflow/config-full.yaml` from the repository root, on a
# login node. Edit the partitions (and account) for your cluster; the
# per-rule cores, memory and minutes are in the workflow's config file.
slurm: true
jobs: 200
retries: 2
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  - slurm_partition=cpu
set-resources:
  - render:slurm_partition=gpu
  - render:slurm_extra='--gres=gpu:1'
  - render:gpu=1
# Bundle the short score jobs of a view into one Slurm job each.
groups:
  - score=score
group-components:
  - score=16
