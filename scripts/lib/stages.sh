# Stages of a first run, shared by scripts/setup, scripts/test and scripts/demo (sourced, not
# run): each stage prints one line as it starts and how long it took as it ends; what its
# commands print goes to a log file, and a stage that fails prints where that log is and its
# last lines. On a terminal the build's percentage updates in place; elsewhere (CI, a pipe) it
# prints a line at every tenth.

# The tool that sources this, for its messages ("saycan setup").
stages_name="${stages_name:-saycan}"

stage_started=0
stage() {
  stage_started=$SECONDS
  echo "$stages_name: $*"
}

stage_done() {
  echo "$stages_name:   done in $(elapsed $((SECONDS - stage_started)))${1:+, $1}"
}

elapsed() {
  local s=$1
  if ((s >= 60)); then printf '%d min %02d s' $((s / 60)) $((s % 60)); else printf '%d s' "$s"; fi
}

# Prints where LOG is and its last lines, to stderr, then fails the stage.
stage_failed() {
  local log=$1 what=$2
  {
    echo "$stages_name: $what failed; the last lines of its log, $log:"
    tail -n 30 "$log" | sed 's/^/  | /'
    echo "$stages_name: the full log is $log"
  } >&2
  exit 1
}

# run_logged LOG WHAT COMMAND...: runs COMMAND with everything it prints appended to LOG.
run_logged() {
  local log=$1 what=$2
  shift 2
  "$@" >>"$log" 2>&1 || stage_failed "$log" "$what"
}

# build_logged LOG COMMAND...: runs a CMake build with its output appended to LOG, showing
# make's percentage as it goes.
build_logged() {
  local log=$1
  shift
  local status=0 shown=-1 percent line
  local tty=no
  [ -t 1 ] && tty=yes
  # The build's own status, not the filter's, decides.
  set +e
  "$@" 2>&1 | tee -a "$log" | while IFS= read -r line; do
    [[ $line =~ ^\[\ *([0-9]+)%\] ]] || continue
    percent=${BASH_REMATCH[1]}
    if [ "$tty" = yes ]; then
      ((percent != shown)) && printf '\r%s:   building %3d%%' "$stages_name" "$percent"
      shown=$percent
    elif ((percent / 10 > shown)); then
      shown=$((percent / 10))
      echo "$stages_name:   building $percent%"
    fi
  done
  status=${PIPESTATUS[0]}
  set -e
  [ "$tty" = yes ] && printf '\r\033[K'
  ((status == 0)) || stage_failed "$log" "the build"
}

# ctest_logged LOG CTEST-ARGS...: runs ctest with its output appended to LOG, showing how many
# tests have finished and every one that did not pass, then ctest's summary.
ctest_logged() {
  local log=$1
  shift
  local tty=no
  [ -t 1 ] && tty=yes
  set +e
  ctest "$@" 2>&1 | tee -a "$log" | {
    shown=-1
    while IFS= read -r line; do
      if [[ $line =~ ^\ *([0-9]+)/([0-9]+)\ Test\ +#[0-9]+: ]]; then
        done_count=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
        if [[ $line != *" Passed "* ]]; then
          [ "$tty" = yes ] && printf '\r\033[K'
          echo "$stages_name:   $line"
        fi
        if [ "$tty" = yes ]; then
          printf '\r%s:   tests %d/%d' "$stages_name" "$done_count" "$total"
        elif ((done_count * 10 / total > shown)); then
          shown=$((done_count * 10 / total))
          echo "$stages_name:   tests $done_count/$total"
        fi
      elif [[ $line =~ tests\ passed,|^Total\ Test\ time ]]; then
        [ "$tty" = yes ] && printf '\r\033[K'
        echo "$stages_name:   $line"
      fi
    done
  }
  local status=${PIPESTATUS[0]}
  set -e
  ((status == 0)) || stage_failed "$log" "the tests"
}
