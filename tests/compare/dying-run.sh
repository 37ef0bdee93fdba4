#!/bin/sh
# A sudodem-run that dies (SIGKILL) when given the plugin directory "stiffer", and is the
# real one ($SUDODEM_TEST_REAL_RUN) otherwise: sudodem-compare must report the dead run,
# with its log, and not wait for the other.
case "$*" in
  *compare/stiffer*)
    echo "dying-run.sh: about to be killed"
    kill -9 $$
    ;;
esac
exec "$SUDODEM_TEST_REAL_RUN" "$@"
