# gooch in GitLab CI: a suite as `parallel: N` jobs, one shard each, cut by
# the case times the last run recorded, merged into one JUnit report whose
# failing cases show their actual and difference images in the merge
# request. Copy into .gitlab-ci.yml and set SUITE and N. There is no index
# arithmetic here: `--shard auto` reads CI_NODE_INDEX and CI_NODE_TOTAL,
# which `parallel` sets.
#
# tests/ci/ci_examples_test.py runs each job's `script` locally, as N
# processes with the variables GitLab sets, and checks what they produce.
stages: [check, merge]

variables:
  SUITE: references/paper

.gooch:
  image: debian:bookworm
  before_script:
    - tools/setup-deps.sh               # as root in the image: apt-get, no sudo
    - cmake --preset release && cmake --build --preset release -j "$(nproc)"
    - export PATH="$PWD/build/release:$PATH"

check:
  extends: .gooch
  stage: check
  parallel: 4
  # The times the last merge recorded; on the first run there is none, and
  # the shards are cut by count.
  cache:
    key: gooch-durations
    paths: [gooch-durations.json]
    policy: pull
  script:
    - gooch check "$SUITE" --shard auto --durations gooch-durations.json --ci none --out "out/shard-$CI_NODE_INDEX"
  artifacts:
    when: always
    paths: [out/]

merge:
  extends: .gooch
  stage: merge
  when: always                # the shards fail when a case fails; merge anyway
  cache:
    key: gooch-durations
    paths: [gooch-durations.json]
    policy: push
  # Refuses a missing or doubled shard, or shards of another suite, gooch
  # or renderer; the merged folder holds the images its JUnit attaches.
  script:
    - gooch report merge out/shard-*/results.json --out out/merged --ci gitlab --write-durations gooch-durations.json
  artifacts:
    when: always
    paths: [out/merged/]
    reports:
      junit: out/merged/junit.xml
