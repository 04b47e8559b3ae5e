# Sourced by the bench_*.sh scripts: which granwave a measurement used, and where.
# Sets COMMIT from the build directory $1 (its source tree's git state).
describe_build() {
  local build=$1 src
  src="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)"
  if [[ -n "$src" ]] && git -C "$src" rev-parse --git-dir > /dev/null 2>&1; then
    COMMIT="$(git -C "$src" log -1 --format='%h %ad' --date=iso)"
    [[ -z "$(git -C "$src" status --porcelain -- src include drivers CMakeLists.txt)" ]] ||
      COMMIT+=" (working tree differs in src/, include/, drivers/ or CMakeLists.txt)"
  else
    COMMIT="unknown: $build was configured from ${src:-?}, not a git checkout"
    [[ -f "$src/.bench-commit" ]] && COMMIT="$(cat "$src/.bench-commit") (export in $src)"
  fi
}

# The CPU, its SIMD flags (quoted with every speed figure) and the load right now.
machine_line() {
  local flags
  flags="$(lscpu | sed -n 's/^Flags: *//p' | tr ' ' '\n' |
    grep -xE 'sse4_2|avx|avx2|fma|avx512(f|dq|bw|vl|_vnni|vbmi)' | tr '\n' ' ')"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc --all) cores; SIMD flags: ${flags% }; $(date -Iseconds); load $(cut -d' ' -f1-3 /proc/loadavg)"
}
