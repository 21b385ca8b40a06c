#!/usr/bin/env bash
# Whose crash a libFuzzer crash log shows: the first stack frame that is
# neither a runtime's (the C and C++ libraries, the loader, glibc's own
# sources, the sanitizers) nor libFuzzer's (its `fuzzer::` frames, which
# print the stack of a deadly signal). Prints "assimp" (exit 0) when that
# frame is in libassimp, else "ours: FRAME" (exit 1; also when no frame is
# left). scripts/run-fuzz.sh judges each crash of fuzz_model_memory by it;
# lint.fuzz_crash_owner tests it on saved logs (tests/fuzz/crash-logs/).
#
#   scripts/fuzz-crash-owner.sh LOG
set -uo pipefail
log=${1:?usage: fuzz-crash-owner.sh LOG}
runtime='libc\.so|libstdc\+\+|libgcc|libm\.so|ld-linux|compiler-rt|/sanitizer_common/|/asan/|/ubsan/|__asan|__ubsan|__sanitizer|__interceptor'
glibc_sources=' in [^ ]+ (\.\./)?(nptl|signal|stdlib|assert|csu|sysdeps|libio|malloc|string|posix)/'
libfuzzer=' in fuzzer::|/lib/fuzzer/'
frame=$(grep -E '^ +#[0-9]+ ' "$log" | grep -vE "$runtime" | grep -vE "$glibc_sources" | grep -vE "$libfuzzer" | head -1)
if [[ $frame == *libassimp* ]]; then
  echo assimp
  exit 0
fi
echo "ours: ${frame:-no stack frame outside the runtimes}"
exit 1
