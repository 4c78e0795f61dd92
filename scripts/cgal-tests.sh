#!/usr/bin/env bash
# CMake/CTest harness of evd against Debian's CGAL 5.5, then the packaging checks.
#
#   1. cmake -S ctest -B build/ctest -DCMAKE_BUILD_TYPE=Release   (builds evd with cargo too)
#   2. cmake --build build/ctest -j2
#   3. ctest --test-dir build/ctest --output-on-failure           (dt_*, rt_*, cdt_*, api_* tests)
#   4. install evd to a temporary prefix, then: file layout, SONAME (readelf), the consumer
#      example examples/consumer (find_package(evd CONFIG) + evd::evd / evd::evd_static), the
#      contacts example examples/contacts (10 `i j area` lines on data/1crn.xyzr), the C++
#      example examples/cpp (10 atoms with the most neighbours on 1crn, their region volumes and
#      areas, checked against the face count and the isoperimetric inequality; a failing
#      evd_build reported through its exception), and pkg-config --cflags --libs evd (compile,
#      link and run main.c with those flags)
#   5. the RESULT line of every comparison test (numbers: counts, Jaccard, deviations, times)
#
# Needs: cmake (>= 3.20 for ctest --test-dir), libcgal-dev, libgmp-dev, libmpfr-dev, g++,
# valgrind, pkg-config, readelf (binutils), cargo. scripts/test.sh installs the packages; this
# script only checks for them. Environment: EVD_CGAL_BUILD_DIR (default build/ctest),
# EVD_CGAL_JOBS (default 2), CTEST_ARGS (extra ctest arguments, e.g. "-R dt_").
set -uo pipefail

cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=${EVD_CGAL_BUILD_DIR:-build/ctest}
JOBS=${EVD_CGAL_JOBS:-2}
export PATH="$HOME/.cargo/bin:$PATH"
START=$SECONDS

die() {
    echo "cgal-tests.sh: ERROR: $*" >&2
    exit 1
}

# --- prerequisites ---------------------------------------------------------------------------
command -v cmake >/dev/null 2>&1 ||
    die "cmake is not installed (apt-get install -y cmake; scripts/test.sh installs everything)"
cmake_version=$(cmake --version | awk 'NR == 1 {print $3}')
if [ "$(printf '%s\n%s\n' 3.20 "$cmake_version" | sort -V | head -n1)" != 3.20 ]; then
    die "cmake $cmake_version is older than 3.20 (needed for ctest --test-dir)"
fi
cgal_config=""
for d in /usr/lib/*/cmake/CGAL /usr/lib/cmake/CGAL /usr/local/lib/cmake/CGAL /usr/share/cmake/CGAL; do
    if [ -f "$d/CGALConfig.cmake" ]; then cgal_config=$d/CGALConfig.cmake; break; fi
done
[ -n "$cgal_config" ] || [ -n "${CGAL_DIR:-}" ] ||
    die "CGAL is not installed (no CGALConfig.cmake): apt-get install -y libcgal-dev libgmp-dev libmpfr-dev"
for h in gmp.h mpfr.h; do
    found=""
    for f in /usr/include/"$h" /usr/include/*-linux-gnu/"$h" /usr/local/include/"$h"; do
        [ -f "$f" ] && found=$f
    done
    [ -n "$found" ] || die "$h not found: apt-get install -y libgmp-dev libmpfr-dev"
done
for tool in c++ cc cargo valgrind pkg-config readelf; do
    command -v "$tool" >/dev/null 2>&1 || die "$tool not found"
done
echo "cgal-tests.sh: cmake $cmake_version, CGAL at ${CGAL_DIR:-${cgal_config%/*}}, $(cargo --version)"

# --- configure, build, ctest -----------------------------------------------------------------
cmake -S ctest -B "$BUILD" -DCMAKE_BUILD_TYPE=Release || die "configure failed"
t0=$SECONDS
cmake --build "$BUILD" -j"$JOBS" || die "build failed"
build_seconds=$((SECONDS - t0))

t0=$SECONDS
ctest_log=$(mktemp)
# shellcheck disable=SC2086
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" ${CTEST_ARGS:-} 2>&1 | tee "$ctest_log"
ctest_rc=${PIPESTATUS[0]}
ctest_seconds=$((SECONDS - t0))
ctest_total=$(sed -n 's/.*tests failed out of \([0-9][0-9]*\).*/\1/p' "$ctest_log" | tail -n1)
ctest_failed=$(sed -n 's/.* \([0-9][0-9]*\) tests failed out of.*/\1/p' "$ctest_log" | tail -n1)
rm -f "$ctest_log"
ctest_total=${ctest_total:-0}
ctest_failed=${ctest_failed:-0}
if [ "$ctest_rc" -ne 0 ] && [ "$ctest_failed" -eq 0 ]; then ctest_failed=1; fi

# --- packaging -------------------------------------------------------------------------------
echo
echo "=== packaging checks"
pass=0
fail=0
ok() { echo "  [ok]   $*"; pass=$((pass + 1)); }
bad() { echo "  [FAIL] $*"; fail=$((fail + 1)); }

# Checks the output of examples/cpp on 1crn (327 balls). Every line must be well formed, the
# counts non-increasing, and the numbers must obey what any Voronoi diagram does:
#  - every face has two balls, so the neighbour counts sum to 2 x faces;
#  - a bounded region is a closed solid with at least 4 faces, volume V > 0 and surface area A
#    with A^3 >= 36 pi V^2 (the isoperimetric inequality; equality only for a ball, so a volume
#    or an area off by a large factor, e.g. the bound ball's, fails it).
check_cpp_neighbours() {
    local out=$1 problems
    # No {4} in the regular expressions: mawk, Debian's default awk, has no intervals.
    problems=$(printf '%s\n' "$out" | awk '
        NR <= 10 {
            if ($0 !~ /^[0-9]+ [0-9]+ [0-9]+\.[0-9][0-9][0-9][0-9] [0-9]+\.[0-9][0-9][0-9][0-9] (bounded|clipped)$/) {
                print "line " NR " malformed: " $0; next
            }
            if (NR > 1 && $2 > prev) print "line " NR " has more neighbours than line " NR - 1
            prev = $2
            if ($5 == "bounded" && ($2 < 4 || $3 <= 0 || $4 ^ 3 < 36 * 3.14159265358979 * $3 ^ 2 * (1 - 1e-9)))
                print "line " NR " is not a closed solid: " $0
            next
        }
        NR == 11 {
            if ($0 !~ /^# balls 327 faces [0-9]+ neighbours [0-9]+$/) { print "summary malformed: " $0; next }
            if ($7 != 2 * $5) print "neighbours " $7 " != 2 x faces " $5
            next
        }
        { print "extra line " NR ": " $0 }
        END { if (NR != 11) print NR " lines, want 11" }')
    if [ -z "$problems" ]; then
        ok "examples/cpp on 1crn: $(echo "$out" | tail -n1), most neighbours: $(echo "$out" | head -n1)"
    else
        bad "examples/cpp on 1crn: $problems"; printf '%s\n' "$out" | sed 's/^/    /'
    fi
}

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
PREFIX=$WORK/prefix
version=$(sed -n 's/^version *= *"\([0-9.]*\)".*/\1/p' Cargo.toml | head -n1)
major=${version%%.*}

if cmake --install "$BUILD/evd" --prefix "$PREFIX" >"$WORK/install.log" 2>&1; then
    ok "cmake --install to a temporary prefix"
else
    bad "cmake --install failed:"; cat "$WORK/install.log"
fi
LIB=$PREFIX/lib
for f in "lib/libevd.so.$version" lib/libevd.a include/evd.h lib/cmake/evd/evdConfig.cmake \
         lib/cmake/evd/evdConfigVersion.cmake lib/cmake/evd/evdTargets.cmake lib/pkgconfig/evd.pc; do
    [ -f "$PREFIX/$f" ] || bad "installed file missing: $f"
done
if [ "$(readlink "$LIB/libevd.so.$major")" = "libevd.so.$version" ] &&
   [ "$(readlink "$LIB/libevd.so")" = "libevd.so.$major" ]; then
    ok "libevd.so -> libevd.so.$major -> libevd.so.$version"
else
    bad "symlinks: libevd.so -> '$(readlink "$LIB/libevd.so")', libevd.so.$major -> '$(readlink "$LIB/libevd.so.$major")'"
fi

soname=$(readelf -d "$LIB/libevd.so" 2>/dev/null | grep SONAME)
echo "  readelf -d libevd.so | grep SONAME: ${soname:-(none)}"
case "$soname" in
    *"[libevd.so.$major]"*) ok "SONAME libevd.so.$major" ;;
    *) bad "SONAME is not libevd.so.$major" ;;
esac

# Configures and builds examples/$1 against the install, as a user's project would
# (find_package(evd CONFIG REQUIRED)), into $WORK/$1; the log is $WORK/$1.log.
build_example() {
    cmake -S "examples/$1" -B "$WORK/$1" -DCMAKE_PREFIX_PATH="$PREFIX" \
        -DCMAKE_BUILD_TYPE=Release >"$WORK/$1.log" 2>&1 &&
        cmake --build "$WORK/$1" >>"$WORK/$1.log" 2>&1
}

# consumer example: find_package(evd CONFIG REQUIRED) against the install
if build_example consumer; then
    ok "examples/consumer configures (find_package(evd CONFIG REQUIRED)) and builds"
    grep -- "found evd" "$WORK/consumer.log" | sed 's/^/  /'
    needed=$(readelf -d "$WORK/consumer/app" | grep NEEDED | grep -o 'libevd[^]]*')
    [ "$needed" = "libevd.so.$major" ] && ok "app records NEEDED $needed" ||
        bad "app records NEEDED '${needed}', want libevd.so.$major"
    for exe in app app_static; do
        if out=$("$WORK/consumer/$exe" 2>&1); then
            ok "consumer $exe runs: $(echo "$out" | head -n1)"
        else
            bad "consumer $exe failed: $out"
        fi
    done
    readelf -d "$WORK/consumer/app_static" | grep -q 'libevd' &&
        bad "app_static depends on libevd.so" || ok "app_static is linked statically against evd"
else
    bad "examples/consumer failed to configure or build:"; cat "$WORK/consumer.log"
fi

# contacts example: the same find_package(evd CONFIG REQUIRED) build; 10 `i j area` lines on 1crn
if build_example contacts; then
    ok "examples/contacts configures (find_package(evd CONFIG REQUIRED)) and builds"
    if out=$("$WORK/contacts/contacts" "$ROOT/data/1crn.xyzr" 2>"$WORK/contacts.err"); then
        lines=$(printf '%s\n' "$out" | grep -cE '^[0-9]+ [0-9]+ [0-9]+\.[0-9]+$')
        [ "$lines" -eq 10 ] && [ "$(printf '%s\n' "$out" | wc -l)" -eq 10 ] &&
            ok "contacts on 1crn prints 10 contacts, largest: $(echo "$out" | head -n1)" ||
            bad "contacts on 1crn printed $lines well-formed lines, want 10: $out"
    else
        bad "contacts failed: $out $(cat "$WORK/contacts.err")"
    fi
else
    bad "examples/contacts failed to configure or build:"; cat "$WORK/contacts.log"
fi

# C++ example: find_package(evd CONFIG REQUIRED) from a CXX-only project; on 1crn 10 lines
# `ball neighbours volume area bounded|clipped`, most neighbours first, then the summary
# `# balls 327 faces F neighbours S`
if build_example cpp; then
    ok "examples/cpp (C++17) configures (find_package(evd CONFIG REQUIRED)) and builds"
    if out=$("$WORK/cpp/neighbours" "$ROOT/data/1crn.xyzr" 2>"$WORK/cpp.err"); then
        check_cpp_neighbours "$out"
    else
        bad "examples/cpp neighbours failed: $out $(cat "$WORK/cpp.err")"
    fi
    # A library failure must come back as the C++ exception with evd's message, exit 1.
    printf '0 0 0 1\n1 0 0 -1\n' >"$WORK/negative.xyzr"
    "$WORK/cpp/neighbours" "$WORK/negative.xyzr" >/dev/null 2>"$WORK/cpp.err"
    rc=$?
    grep -q 'evd_build: .*negative' "$WORK/cpp.err" && [ "$rc" -eq 1 ] &&
        ok "examples/cpp reports a negative radius: $(cat "$WORK/cpp.err")" ||
        bad "examples/cpp on a negative radius: exit $rc, stderr '$(cat "$WORK/cpp.err")'"
else
    bad "examples/cpp failed to configure or build:"; cat "$WORK/cpp.log"
fi

# pkg-config
export PKG_CONFIG_PATH=$LIB/pkgconfig
pc_version=$(pkg-config --modversion evd 2>&1)
pc_flags=$(pkg-config --cflags --libs evd 2>&1)
echo "  pkg-config --cflags --libs evd: $pc_flags"
[ "$pc_version" = "$version" ] && ok "pkg-config --modversion evd = $pc_version" ||
    bad "pkg-config --modversion evd = '$pc_version', want $version"
# shellcheck disable=SC2086
if cc -std=c11 -o "$WORK/app_pc" examples/consumer/main.c $pc_flags 2>"$WORK/pc.log" &&
   out=$(LD_LIBRARY_PATH=$(pkg-config --variable=libdir evd) "$WORK/app_pc" 2>&1); then
    ok "cc main.c \$(pkg-config --cflags --libs evd) builds and runs: $(echo "$out" | head -n1)"
else
    bad "pkg-config build/run failed: $(cat "$WORK/pc.log") ${out:-}"
fi

# --- numbers ---------------------------------------------------------------------------------
echo
echo "=== results of the comparison tests (from $BUILD/Testing/Temporary/LastTest.log)"
grep -h '^RESULT ' "$BUILD/Testing/Temporary/LastTest.log" 2>/dev/null | sort || echo "  (none)"

echo
echo "cgal-tests.sh: build ${build_seconds} s, ctest ${ctest_seconds} s, total $((SECONDS - START)) s"
echo "cgal-tests.sh: ctest $((ctest_total - ctest_failed))/$ctest_total passed; packaging $pass passed, $fail failed"
total_pass=$((ctest_total - ctest_failed + pass))
total_fail=$((ctest_failed + fail))
echo "cgal-tests: $total_pass passed, $total_fail failed"
[ "$total_fail" -eq 0 ]
