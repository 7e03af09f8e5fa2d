# Release: one QuadBlast.fmu with linux64 (glibc 2.17+), win64 and darwin64 binaries.
#
# linux64 and win64 are built and tested on Ubuntu exactly as `cargo xtask test` does
# on the project's CI (zig for glibc 2.17, mingw-w64 for Windows, the wine run, the
# import/export/glibc checks); darwin64 is built on macOS (a universal x86_64 +
# arm64 dylib). `cargo xtask merge` combines the two FMUs (it refuses if their model
# descriptions or GUIDs differ, i.e. if they were not built from the same sources),
# and the result is attached to the GitHub release of the tag.
name: release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: write

jobs:
  linux-windows:
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - name: Tools (mingw-w64, wine, libclang for bindgen)
        run: |
          sudo apt-get update
          sudo apt-get install -y --no-install-recommends gcc-mingw-w64-x86-64 wine64 libclang-dev python3-venv
      - name: Rust
        run: |
          rustup toolchain install stable --profile minimal
          rustup target add x86_64-pc-windows-gnu
      - name: Build and test (cargo xtask test builds target/fmu/QuadBlast.fmu)
        run: cargo xtask test
      - uses: actions/upload-artifact@v4
        with:
          name: fmu-linux-windows
          path: target/fmu/QuadBlast.fmu
          if-no-files-found: error

  darwin:
    runs-on: macos-14
    steps:
      - uses: actions/checkout@v4
      - name: Rust (both macOS architectures, for a universal dylib)
        run: |
          rustup toolchain install stable --profile minimal
          rustup target add x86_64-apple-darwin aarch64-apple-darwin
      - name: Build the FMU (darwin64) and its Rust tests
        run: |
          cargo test --release --workspace
          cargo xtask fmu
      - uses: actions/upload-artifact@v4
        with:
          name: fmu-darwin
          path: target/fmu/QuadBlast.fmu
          if-no-files-found: error

  merge:
    needs: [linux-windows, darwin]
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          name: fmu-linux-windows
          path: linux-windows
      - uses: actions/download-artifact@v4
        with:
          name: fmu-darwin
          path: darwin
      - name: Merge
        run: |
          rustup toolchain install stable --profile minimal
          mkdir -p dist
          cargo xtask merge linux-windows/QuadBlast.fmu darwin/QuadBlast.fmu -o dist/QuadBlast.fmu
      - uses: actions/upload-artifact@v4
        with:
          name: QuadBlast.fmu
          path: dist/QuadBlast.fmu
          if-no-files-found: error
      - name: Attach to the release
        if: startsWith(github.ref, 'refs/tags/')
        env:
          GH_TOKEN: ${{ github.token }}
          TAG: ${{ github.ref_name }}
        run: |
          gh release view "$TAG" >/dev/null 2>&1 || gh release create "$TAG" --title "QuadBlast $TAG" --notes "FMI 2.0 Co-Simulation FMU: linux64 (glibc 2.17+), win64, darwin64."
          gh release upload "$TAG" dist/QuadBlast.fmu --clobber
