# Sourced by the tests that kill a run mid-way (bash).
# rank_pid LAUNCHER RANK: the pid of MPI rank RANK among the children of
# the mpirun with pid LAUNCHER, once it started (empty if it never did).
rank_pid() {
  local launcher=$1 rank=$2 pid
  for _ in $(seq 1 600); do
    for pid in $(pgrep -P "$launcher" 2>/dev/null); do
      if { tr '\0' '\n' < "/proc/$pid/environ"; } 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then
        echo "$pid"
        return
      fi
    done
    sleep 0.02
  done
}
# kill_after_records RUNNER VICTIM JOURNAL: kill -9 VICTIM once JOURNAL
# holds its header (the spec) and about 20 kB of records, while RUNNER
# (the run's process or its mpirun) still runs.
kill_after_records() {
  local runner=$1 victim=$2 journal=$3 header
  while [ ! -s "$journal" ] && kill -0 "$runner" 2>/dev/null; do sleep 0.01; done
  header=$(stat -c %s "$journal" 2>/dev/null || echo 0)
  while [ "$(stat -c %s "$journal" 2>/dev/null || echo 0)" -lt $((header + 20000)) ] &&
    kill -0 "$runner" 2>/dev/null; do sleep 0.01; done
  kill -9 "$victim"
}
