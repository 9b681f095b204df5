#!/bin/sh
# run.sh BILAYER DIR: runs every case of DIR/expected.txt and checks the exit status and that
# stderr is one line containing the expected text. A case named CMD is a bare command line (its
# arguments after `bilayer`); any other runs `bilayer scenario DIR/cases/FILE ARGS`.
bilayer=$1 dir=$2 fails=0 count=0
cd "$(mktemp -d)" || exit 1 # cases that write files write them here
while IFS='|' read -r file args status text; do
  case "$file" in \#*|"") continue ;; esac
  file=$(echo $file) args=$(echo $args) status=$(echo $status)
  text=$(echo "$text" | sed 's/^ *//;s/ *$//')
  limit=""
  case "$args" in TIMEOUT=*) limit="timeout --preserve-status -s INT ${args#TIMEOUT=}"; args="" ;; esac
  # shellcheck disable=SC2086
  if [ "$file" = CMD ]; then
    err=$(cd "$dir/cases" && $limit "$bilayer" $args 2>&1 >/dev/null)
  else
    err=$($limit "$bilayer" scenario "$dir/cases/$file" $args 2>&1 >/dev/null)
  fi
  got=$?
  count=$((count + 1))
  lines=$(printf '%s\n' "$err" | wc -l)
  if [ "$got" = "$status" ] && [ "$lines" = 1 ] && printf '%s' "$err" | grep -qF -- "$text"; then
    echo "ok    $file $args -> $got: $err"
  else
    echo "FAIL  $file $args -> status $got (want $status), $lines line(s): $err"
    echo "      expected to contain: $text"
    fails=$((fails + 1))
  fi
done < "$dir/expected.txt"
echo "$count cases, $fails failed"
[ "$fails" = 0 ]
