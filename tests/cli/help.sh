#!/usr/bin/env bash
# docs/CLI.md and the --help texts agree: the exit statuses (both come from the ExitStatus table of
# cli/src/app.cpp), and every option of every command (cli/src/commands/) is documented in docs/CLI.md
# and exists.
source "$(dirname "$0")/common.sh"
DOC="$SRC/docs/CLI.md"

expect_status 0 "$RCAC" --help
HELP=$OUT
# Exit statuses: each row "| N | meaning |" of the doc's table, without Markdown quotes and escapes,
# is line "  N meaning" of the help, and there are as many of each.
rows=$(sed -n '/^## Exit statuses/,/^## /p' "$DOC" | grep -E '^\| [0-9] \|')
[ "$(printf '%s\n' "$rows" | grep -c .)" -eq "$(printf '%s\n' "$HELP" | grep -cE '^  [0-9] ')" ] ||
  fail "docs/CLI.md and rcac --help list different numbers of exit statuses"
while IFS= read -r row; do
  n=$(printf '%s' "$row" | cut -d'|' -f2 | tr -d ' ')
  meaning=$(printf '%s' "$row" | sed -E 's/^\| [0-9] \| (.*) \|$/\1/' | tr -d '`\\')
  printf '%s\n' "$HELP" | grep -qxF "  $n $meaning" || fail "exit status $n: docs/CLI.md says '$meaning', rcac --help does not"
done <<<"$rows"

# Options: every --flag in a command's help is in docs/CLI.md, and every --flag the doc's synopsis
# gives for the command is in its help.
for cmd in run "scenario show" "scenario list" eval "golden generate" "golden verify" compare; do
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" $cmd --help
  flags=$(printf '%s\n' "$OUT" | grep -oE '(^|[ ,])--[A-Za-z][A-Za-z-]*' | sed -E 's/^[ ,]//' | sort -u)
  for f in $flags; do
    [ "$f" = --help ] && continue
    grep -qF -- "$f" "$DOC" || fail "rcac $cmd: option $f is not in docs/CLI.md"
  done
  case $cmd in scenario*) continue ;; esac  # one synopsis line for list and show
  first=${cmd%% *}
  rest=${cmd#"$first"}
  # The command's synopsis lines: from "rcac FIRST [REST]" to the next "rcac ..." line.
  # (A synopsis ends at the next rcac line or at the end of its fenced block.)
  synopsis=$(awk '/^```/ { inside = !inside; print "```"; next } inside' "$DOC" |
             sed -n -E "/^rcac +$first +${rest# }/,/^(rcac |\`\`\`)/p" | sed -E '1!{/^(rcac |```)/d}')
  [ -n "$synopsis" ] || fail "docs/CLI.md: no synopsis for rcac $cmd"
  for f in $(printf '%s\n' "$synopsis" | grep -oE -- '--[A-Za-z][A-Za-z-]*' | sort -u); do
    printf '%s\n' "$flags" | grep -qxF -- "$f" || fail "docs/CLI.md gives $f for rcac $cmd; its --help does not"
  done
done
echo "cli help: OK"
