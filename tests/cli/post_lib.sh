# The harness shared by test_post_cli.sh and test_post_more_cli.sh, sourced
# after HERE (this folder) and CHECK (the post_check.py command) are set:
# the counters fails and checks, the scratch folder $tmp (removed on exit),
# bad MESSAGE, check NAME EXPECTED_EXIT(S) COMMAND... and py ARGS... (a
# post_check.py check).
# ASan builds: leaks of fontconfig/libltdl (PLplot's cairo driver) and
# OpenMPI are not ours
export LSAN_OPTIONS="suppressions=$HERE/lsan-post.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
fails=0 checks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { fails=$((fails + 1)); echo "FAIL $*"; }
check() { # NAME EXPECTED_EXIT(S: "3|4") COMMAND...
  local name=$1 want=$2; shift 2
  checks=$((checks + 1))
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if ! [[ "$got" =~ ^($want)$ ]]; then
    bad "$name: exit $got, expected $want"; sed 's/^/  stderr: /' "$tmp/err" | head -5
  fi
}
py() { checks=$((checks + 1)); $CHECK "$@" || fails=$((fails + 1)); }
