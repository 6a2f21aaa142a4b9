# Snakemake 7's own Slurm executor: from the repository root, on a login node,
#   snakemake --profile workflow/profiles/slurm --configfile workflow/config-full.yaml
# Partitions, cores, memory, minutes and the render jobs' GPU are per rule in
# the workflow's config file (its `resources`), the one file to edit.
slurm: true
jobs: 200
retries: 2
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
# Bundle the short score jobs into Slurm jobs of 16.
groups:
  - score=score
group-components:
  - score=16
