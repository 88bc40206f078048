# Snakemake 7 profile for SLURM: one sbatch job per trial, with the resources its rule states
# (threads, resources.mem_mb, resources.runtime in minutes). Use it with
#   gaitkit study study.csv -o OUT -j 50 --profile slurm
# or snakemake ... --profile pipelines/profiles/slurm. Add your site's partition or account
# to `cluster:` (for example `--partition=short --account=lab`).
cluster: >-
  sbatch --parsable
  --job-name=gaitkit-{rule}-{wildcards}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=logs/slurm/{rule}-%j.out
cluster-status: status.py
cluster-cancel: scancel
jobs: 50
latency-wait: 60
max-jobs-per-second: 10
max-status-checks-per-second: 2
keep-going: true
printshellcmds: true
