#!/usr/bin/env bash
# The shipped configuration files (deploy/config/*.yaml) are made from the parameters'
# declarations: `tiki-<name> --print_defaults` for each process, tiki-physics-file for physics.yaml.
#   deploy/config-files.sh [--bin DIR] [NAME ...]            checks that each file is what its
#                                                            declarations make
#   deploy/config-files.sh --update [--bin DIR] [NAME ...]   rewrites the files from them
# DIR: the built programs (default build/bin); NAME: skills, physics, ... (default: every file).
# Runs no program beyond printing its defaults.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
update=false
bin=$root/build/bin
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --update) update=true ;;
    --bin) bin=$2; shift ;;
    *) names+=("$1") ;;
  esac
  shift
done
if [ ${#names[@]} -eq 0 ]; then
  for file in "$root"/deploy/config/*.yaml; do names+=("$(basename "$file" .yaml)"); done
fi
failed=0
for name in "${names[@]}"; do
  file=$root/deploy/config/$name.yaml
  if [ "$name" = physics ]; then prog=("$bin/tiki-physics-file"); else prog=("$bin/tiki-$name" --print_defaults); fi
  if [ ! -x "${prog[0]}" ]; then
    echo "config-files: $file has no program ${prog[0]}" >&2
    failed=1
    continue
  fi
  made=$("${prog[@]}")
  if $update; then
    printf '%s\n' "$made" > "$file"
  elif ! diff -u --label "$file (shipped)" --label "$file (declarations)" "$file" <(printf '%s\n' "$made"); then
    echo "config-files: $file differs from the declarations; run deploy/config-files.sh --update" >&2
    failed=1
  fi
done
[ $failed -eq 0 ] && ! $update && echo "config-files: the files checked are what their declarations make"
exit $failed
