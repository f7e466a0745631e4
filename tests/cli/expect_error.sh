#!/usr/bin/env bash
# expect_error.sh CODE REGEX CMD ARGS...: CMD must exit with CODE and print exactly one line
# to stderr, matching the extended regular expression REGEX.
set -u
code=$1 regex=$2
shift 2
err=$(mktemp)
"$@" >/dev/null 2>"$err"
got=$?
lines=$(wc -l <"$err")
msg=$(cat "$err")
rm -f "$err"
if [ "$got" -ne "$code" ]; then echo "exit code $got, expected $code; stderr: $msg"; exit 1; fi
if [ "$lines" -ne 1 ]; then echo "expected one line on stderr, got $lines: $msg"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$msg"; then echo "stderr '$msg' does not match /$regex/"; exit 1; fi
echo "ok: $msg"
