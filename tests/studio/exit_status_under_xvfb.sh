#!/usr/bin/env bash
# Runs a program under xvfb-run and prints "exit status N" with the program's own exit status
# (xvfb-run's can be its own: "problem while cleaning up temporary directory" gives 5 when
# several servers start and stop at once under a parallel ctest).
# Usage: exit_status_under_xvfb.sh XVFB_RUN PROGRAM [ARGS...]
xvfb=$1
shift
"$xvfb" -a -s '-screen 0 1600x1000x24' bash -c '"$@"; echo "exit status $?"' bash "$@"
