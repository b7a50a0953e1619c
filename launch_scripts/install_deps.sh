#!/usr/bin/env bash
# Installs every Debian (bookworm) package dsim needs to build, test and run.
# Idempotent: apt-get only adds what is missing. Runs as root, or through sudo.
set -euo pipefail
packages=(
  # toolchain; clang and its libFuzzer / sanitizer runtimes for the fuzz targets
  build-essential cmake ninja-build ccache pkg-config git clang libclang-rt-14-dev
  # the format check of the sources (tools/check_format.sh, .clang-format)
  clang-format
  # DDS: Fast DDS 2.9, its IDL compiler (needs a Java runtime, pulled in) and tools
  libfastrtps-dev fastddsgen fastdds-tools
  # another vendor's DDS for the interoperability test: Eclipse Cyclone DDS and its idlc
  cyclonedds-dev cyclonedds-tools
  # physics
  libeigen3-dev libfcl-dev
  # prediction: noise calibration
  libceres-dev
  # rendering: OSMesa off-screen GL (llvmpipe) and PNG frames; ffmpeg for the demo's MP4
  libosmesa6-dev libpng-dev ffmpeg
  # configuration, command lines, logging, JSON; SQLite for dsim record
  libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev libsqlite3-dev
  # sound_node --play: ALSA (the null device for machines without a sound card is alsa-lib's)
  libasound2-dev
  # MCAP recordings (dsim record --out run.mcap): zstd and lz4 chunk compression
  libzstd-dev liblz4-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # procps (ps, pkill) and util-linux (taskset) for the launch scripts; openssl for make_certs.sh
  procps util-linux openssl
  # network namespaces for the multi-host test, the discovery server
  iproute2
  # JSON on the command line for the benchmark scripts; the balance experiment's report and plots
  jq python3 gnuplot-nox
  # dsim bridge: the Foxglove WebSocket server (websocketpp, header-only, on standalone asio)
  libwebsocketpp-dev libasio-dev
  # the browser viewer: three.js through npm; its test drives headless Chromium with Selenium
  nodejs chromium chromium-driver python3-selenium
)
# Debian's npm, unless an npm is there already: a Node.js installed from elsewhere (its nodejs
# package ships its own npm) conflicts with Debian's npm package.
command -v npm >/dev/null || packages+=(npm)
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
# The browser test's chromedriver reaches its server and the browser as "localhost", which a
# minimal system without /etc/hosts (a debootstrap root, some containers) does not resolve.
if ! getent hosts localhost >/dev/null; then
  echo "install_deps: adding localhost to /etc/hosts"
  printf '127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n' | $sudo tee -a /etc/hosts >/dev/null
fi
export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
$sudo apt-get update
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
