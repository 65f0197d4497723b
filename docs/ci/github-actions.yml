# gooch in GitHub Actions: a suite as N jobs of a matrix, one shard each,
# cut by the case times the last run recorded, merged into one report with
# a job summary and an annotation at the suite line of every case that did
# not pass. Copy to .github/workflows/gooch.yml and set SUITE; N is the
# length of the shard list. There is no index arithmetic here: each job
# says GOOCH_SHARD=I/N and `--shard auto` reads it.
#
# tests/ci/ci_examples_test.py runs the steps with an `id` locally, as N
# processes with the variables GitHub sets, and checks what they produce.
name: gooch

on: [push, pull_request]

env:
  SUITE: references/paper

jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:bookworm
    strategy:
      fail-fast: false        # every shard runs: the merge needs them all
      matrix:
        shard: [1, 2, 3, 4]
    env:
      GOOCH_SHARD: ${{ matrix.shard }}/${{ strategy.job-total }}
    steps:
      - uses: actions/checkout@v4
      - name: Build gooch
        run: |
          tools/setup-deps.sh
          cmake --preset release && cmake --build --preset release -j "$(nproc)"
          echo "$PWD/build/release" >> "$GITHUB_PATH"
      # The times the last merge recorded; on the first run there is none,
      # and the shards are cut by count.
      - uses: actions/cache/restore@v4
        with:
          path: gooch-durations.json
          key: gooch-durations-${{ github.run_id }}
          restore-keys: gooch-durations-
      # Annotations and the summary come once, from the merge job.
      - name: Check this shard
        id: shard
        run: gooch check "$SUITE" --shard auto --durations gooch-durations.json --ci none --out "out/shard-${{ matrix.shard }}"
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: gooch-shard-${{ matrix.shard }}
          path: out/shard-${{ matrix.shard }}

  merge:
    needs: check
    if: always()              # the shards fail when a case fails; merge anyway
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - uses: actions/checkout@v4
      - name: Build gooch
        run: |
          tools/setup-deps.sh
          cmake --preset release && cmake --build --preset release -j "$(nproc)"
          echo "$PWD/build/release" >> "$GITHUB_PATH"
      # Each shard's folder as out/gooch-shard-I/.
      - uses: actions/download-artifact@v4
        with:
          pattern: gooch-shard-*
          path: out
      # Refuses a missing or doubled shard, or shards of another suite,
      # gooch or renderer; writes annotations, the job summary, one report
      # folder with the images, and the times for the next run's cut.
      - name: Merge the shards
        id: merge
        run: gooch report merge out/gooch-shard-*/results.json --out out/merged --ci github --write-durations gooch-durations.json
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: gooch-report
          path: out/merged
      - uses: actions/cache/save@v4
        if: always()
        with:
          path: gooch-durations.json
          key: gooch-durations-${{ github.run_id }}
