# CI as a matrix of shards: each shard builds, runs the unit tests, and renders and compares its
# slice of the canonical suite; a last job merges the shards' results into one report and keeps
# the report, the JUnit XML and the browser test's screenshots as artifacts. The same commands
# run locally.
name: crosscheck
on: [push, pull_request]

jobs:
  shard:
    runs-on: ubuntu-latest
    # POV-Ray runs in a private mount namespace (its writes confined to its work folder), which
    # Docker's default seccomp and AppArmor profiles forbid inside a container.
    container:
      image: debian:12
      options: --cap-add SYS_ADMIN --security-opt seccomp=unconfined --security-opt apparmor=unconfined
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git make sudo
      - uses: actions/checkout@v4
      - name: Install, build
        run: make build
      - name: Unit tests
        run: ctest --preset default -L unit --output-junit ${{ github.workspace }}/unit-${{ matrix.shard }}.xml
        if: matrix.shard == 1
      - name: The renderers' facts that no scene shows (docs/povray-facts.md, docs/cycles-facts.md)
        run: ctest --preset default -L facts --output-junit ${{ github.workspace }}/facts.xml
        if: matrix.shard == 2
      - name: Scene tests (this shard's slice)
        run: ctest --preset default -L 'povray' -I ${{ matrix.shard }},,4 --output-junit ${{ github.workspace }}/povray-${{ matrix.shard }}.xml
      - name: Report (this shard's slice)
        run: build/bin/crosscheck report --shard ${{ matrix.shard }}/4 --out out/shard-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: shard-${{ matrix.shard }}
          path: |
            out/shard-${{ matrix.shard }}
            *.xml

  merge:
    needs: shard
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git make sudo
      - uses: actions/checkout@v4
      - run: make build
      - uses: actions/download-artifact@v4
        with:
          path: shards
      - name: Merge the shards into one report
        run: build/bin/crosscheck report --merge shards/shard-*/out/shard-* --out out/report --junit out/report/junit.xml
      - name: Report in a real browser
        run: node tests/browser/report_test.mjs out/report out/report/screenshot
      # The same test on a failing row: the suite with one term broken on purpose (the report
      # exits 1 on its failures, and must name the term and light).
      - name: A report with one term broken on purpose
        run: |
          build/bin/crosscheck report --inject-fault scale:diffuse:spot:1.05 --out out/fault-report > out/fault-report.log || test $? -eq 1
          cat out/fault-report.log
          grep -q "FAIL lambert-spot vs povray: diffuse of light 'spot'" out/fault-report.log
      - name: The failing report in a real browser
        run: node tests/browser/report_test.mjs out/fault-report out/fault-report/screenshot --cause "diffuse of light 'spot'"
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: report
          path: out/report
      # Screenshots at 1366x768 and 1920x1080, of the merged report and of the failing one.
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: report-screenshots
          path: |
            out/report/screenshot-*.png
            out/fault-report/screenshot-*.png
