#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds, and runs the whole test suite
# (unit, property, sampling-soundness and regression tests, plus a smoke run of the benchmarks).
# Usage: scripts/test.sh [--sanitize]   (--sanitize: the ASan + UBSan build, as CI also runs)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh "$@"
build_dir=build
if [ "${1:-}" = "--sanitize" ]; then build_dir=build-asan; fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0  # third-party leaks only
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The sanitizer run looks for memory errors, not statistics: it leaves out the tests that repeat
# the same code on the full tabletop or at default tracing resolution (each 2-4 min under ASan;
# the Release run keeps them), whose small-scene variants (lone can, box behind the can, bin,
# coarse traces) it runs, and the two box soundness tests, which trace a box slice at full
# resolution (11+ min each under ASan; the counterexample searches, the tightness test and the
# concurrent-trace test run the same tracer under the sanitizers in under 20 s each), and five
# of the seven forward-simulation tests of the actions (70-85 s each under ASan, nearly all of it
# the same push-grasp search; two lone-can ones stay, and PushGraspTest covers the box-behind scene),
# and two sampling sweeps of the cylinder's closed form (90-130 s; its other tests stay). With
# all of these in, a clean-clone .ci/run took 63.5 min on this machine; they are ~25 min of it.
# Also left out: the planner's scenario cases (regression.*: whole plans, minutes each under ASan;
# the lone-can plan tests run the same Reconfigure), the time-limit test (it measures wall time,
# which the sanitizers stretch) and two plan command tests that repeat the lone can's plan.
exclude=()
if [ "${1:-}" = "--sanitize" ]; then
  exclude=(-E '^(Tabletop[A-Za-z]*Test\.|PushGraspTest\.FindsAPushGraspOfTheCanOnTheDefaultTabletop|GraspCommandTest\.(FindsAPushGraspOfTheTabletopCan|CanBehindTheCan)|PrecomputeCommandTest\.(FillsTheCacheOnce|UnwritableCache)|GoToActionTest\.PathIntoTheShelf|BoxCaptureTest\.ParallelOrientations|CaptureLibraryTest\.CorruptFiles|CaptureSoundnessTest\.Box(PosesInsideAreCapturedAtEveryExtreme|SweepPosesInsideAreTouchedAndKeptAtEveryExtreme)|LoneCanSimulationTest\.(PushGraspCapturesEveryStartOnUsBoundaryAtTheExtremes|AHalfLengthPushLeavesStartsUncapturedAndOutsideNu|HandBuiltSweepKeepsEveryStartInsideNu)|CanBoxBehindSimulationTest\.|CaptureSoundnessTest\.CylinderPosesInsideAreCapturedAtEveryExtreme|DiskCaptureTest\.EveryRadiusApertureAndDistanceUpToTheLimitGivesAValidPolygon|ReconfigureTest\.(Grasps|MovesTheCan)|CaptureSoundnessTest\.BoxSweepPosesInsideAreKeptByASquareWristEnd|regression\.|ReconfigureTest\.HonoursTheTimeLimit|PlanCommandTest\.(TheSameSeed|AnExpectation))')
fi
ctest --test-dir "$build_dir" --output-on-failure -j 2 "${exclude[@]}"
