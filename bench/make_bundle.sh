#!/usr/bin/env bash
# Packs the Release shadowfit binary with the shared libraries it needs beyond glibc and the
# GL/EGL driver stack, for GPU machines that have no package access:
#   bundle/shadowfit        wrapper: runs bin/shadowfit with lib/ on LD_LIBRARY_PATH
#   bundle/bin/shadowfit    the binary (shaders are embedded)
#   bundle/lib/*.so*        libepoxy, Embree 3 and TBB, libstdc++, ...
# The GL and EGL libraries (libEGL, libGL, libOpenGL, libGLX, libGLdispatch, the vendor driver)
# are deliberately left out: they must come from the machine that runs it.
set -euo pipefail
build=${1:-build/release}
bundle=${2:-bundle}
binary="$build/shadowfit"
[ -x "$binary" ] || { echo "make_bundle: no $binary; build the release preset first" >&2; exit 1; }
rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib"
cp "$binary" "$bundle/bin/"
skip='^(linux-vdso|ld-linux|libc\.|libm\.|libdl\.|libpthread\.|librt\.|libresolv\.|libGL|libEGL|libOpenGL|libGLX|libGLdispatch|libgbm|libdrm|libnvidia|libcuda)'
ldd "$binary" | awk '/=> \// {print $1, $3}' | while read -r name path; do
  if [[ "$name" =~ $skip ]]; then continue; fi
  cp -L "$path" "$bundle/lib/$name"
done
cat > "$bundle/shadowfit" <<'WRAP'
#!/usr/bin/env bash
here=$(cd "$(dirname "$0")" && pwd)
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
exec "$here/bin/shadowfit" "$@"
WRAP
chmod +x "$bundle/shadowfit"
echo "bundle: $bundle ($(ls "$bundle/lib" | wc -l) libraries: $(ls "$bundle/lib" | tr '\n' ' '))"
