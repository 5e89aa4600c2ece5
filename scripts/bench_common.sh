# Sourced (without arguments) by the scripts/bench_*.sh that write a page's benchmark table: from
# the repository root, with a leading --write taken off the caller's arguments (write=1). Sets
#   today, cores, cpu    the date and the machine every table states ("2026-12-18", "2", "AMD EPYC")
#   machine              "$today on $cores cores ($cpu)"
# and offers
#   publish PAGE NAME TEXT    prints TEXT and, with --write, puts it between PAGE's NAME markers.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
write=0
if [ "${1:-}" = "--write" ]; then write=1; shift; fi
today=$(date +%F)
cores=$(nproc --all)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
machine="$today on $cores cores ($cpu)"
publish() {
  echo "$3"
  if [ "$write" -eq 1 ]; then scripts/write_table_block.py "$1" "$2" "$3"; fi
}
