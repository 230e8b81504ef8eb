#!/usr/bin/env bash
# Regenerates the binary files of the bad-input catalogue (maps/*/): the text files (meshes,
# styles) are written by hand. Needs oiiotool (openimageio-tools) and python3; the outputs are
# committed, so tests need neither.
set -euo pipefail
cd "$(dirname "$0")/maps"
style() { printf '%s\n' "$2" > "$1/style.json"; }
placement='{ "follicle_style": 1, "maps": { "placement": "placement.png" } }'
mk() { rm -rf "$1"; mkdir -p "$1"; }

# A 16 x 16 noise map: it does not compress, so half a file really lacks pixel data.
noise() { oiiotool --pattern noise:type=uniform:min=0:max=1 16x16 3 -d "$1" -o "$2"; }

mk truncated_png; noise uint8 /tmp/follicle_noise.png
head -c "$(( $(stat -c %s /tmp/follicle_noise.png) / 2 ))" /tmp/follicle_noise.png > truncated_png/placement.png
style truncated_png "$placement"

mk truncated_exr; noise half /tmp/follicle_noise.exr
head -c "$(( $(stat -c %s /tmp/follicle_noise.exr) / 2 ))" /tmp/follicle_noise.exr > truncated_exr/colour.exr
style truncated_exr '{ "follicle_style": 1, "maps": { "colour": "colour.exr" } }'

mk corrupt_png; cp /tmp/follicle_noise.png corrupt_png/placement.png
# Flip bytes inside the image data (past the 33-byte signature + IHDR): the CRC no longer matches.
python3 - corrupt_png/placement.png <<'PY'
import sys
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
for i in range(60, 80): b[i] ^= 0x5a
open(p, 'wb').write(b)
PY
style corrupt_png "$placement"

mk empty_png; : > empty_png/placement.png; style empty_png "$placement"
mk not_an_image; printf 'PNG? this is a text file\n' > not_an_image/placement.png; style not_an_image "$placement"

mk huge_header; oiiotool --pattern constant:color=0.5,0.5,0.5 2x2 3 -d uint8 -o huge_header/placement.png
# IHDR claims 100000 x 100000 pixels, with a valid CRC, so only the size limit can refuse it.
python3 - huge_header/placement.png <<'PY'
import struct, sys, zlib
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
assert b[12:16] == b'IHDR'
b[16:24] = struct.pack('>II', 100000, 100000)
b[29:33] = struct.pack('>I', zlib.crc32(bytes(b[12:29])) & 0xffffffff)
open(p, 'wb').write(b)
PY
style huge_header "$placement"

mk implausible_size; oiiotool --pattern constant:color=0.5,0.5,0.5 2x2 3 -d uint8 -o implausible_size/placement.png
# IHDR claims 8000 x 8000 pixels (within the size limits) for a file of a few hundred bytes.
python3 - implausible_size/placement.png <<'PY'
import struct, sys, zlib
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
b[16:24] = struct.pack('>II', 8000, 8000)
b[29:33] = struct.pack('>I', zlib.crc32(bytes(b[12:29])) & 0xffffffff)
open(p, 'wb').write(b)
PY
style implausible_size "$placement"

mk one_channel; oiiotool --pattern constant:color=0.5 8x8 1 -d uint8 -o one_channel/placement.png
style one_channel "$placement"
mk two_channels; oiiotool --pattern constant:color=0.5,1 8x8 2 -d uint8 -o two_channels/placement.png
style two_channels "$placement"

mk nan_tif
# A float map with one NaN texel: an uncompressed float TIFF of 0.5 (0x3f000000), one value patched.
oiiotool --pattern constant:color=0.5,0.5,0.5 4x4 3 -d float --compression none -o nan_tif/comb.tif
python3 - nan_tif/comb.tif <<'PY'
import sys
p = sys.argv[1]; b = open(p, 'rb').read()
half = b'\x00\x00\x00\x3f' if b[:2] == b'II' else b'\x3f\x00\x00\x00'
nan = b'\x00\x00\xc0\x7f' if b[:2] == b'II' else b'\x7f\xc0\x00\x00'
i = b.find(half * 48)
assert i >= 0, "pixel data not found"
i += 4 * 3 * 5  # pixel 5 of 16 (x 1, y 1), red
open(p, 'wb').write(b[:i] + nan + b[i + 4:])
PY
style nan_tif '{ "follicle_style": 1, "maps": { "comb": "comb.tif" } }'

# Accepted: 16-bit placement, float colour, a comb of another resolution.
mk mixed_depths_and_sizes
oiiotool --pattern constant:color=0.6,0.5,0 32x16 3 -d uint16 -o mixed_depths_and_sizes/placement.png
oiiotool --pattern fill:top=0.8,0.2,0.1:bottom=0.1,0.2,0.8 8x8 3 -d float -o mixed_depths_and_sizes/colour.exr
oiiotool --pattern constant:color=0.5,1,0.5,1 5x3 4 -d uint8 -o mixed_depths_and_sizes/comb.png
style mixed_depths_and_sizes '{
  "follicle_style": 1,
  "maps": { "placement": "placement.png", "colour": "colour.exr", "comb": "comb.png" },
  "mapping": { "kind": "parametric" },
  "growth": { "max_density": 2, "max_length": 2, "segments": 4 }
}'
# Not bad either: an atlas style whose atlas.off was made for another surface (one triangle):
# growth makes a new atlas, with a warning that the maps will not line up on it.
mk atlas_other_surface
oiiotool --pattern constant:color=1,0.5,0 16x16 3 -d uint8 -o atlas_other_surface/placement.png
style atlas_other_surface '{
  "follicle_style": 1,
  "maps": { "placement": "placement.png" },
  "mapping": { "kind": "atlas", "atlas": { "resolution": 16 } },
  "growth": { "max_density": 2, "max_length": 0.5, "segments": 4 }
}'
printf 'STOFF\n3 1 0\n0 0 0 0.1 0.1\n1 0 0 0.9 0.1\n0 1 0 0.1 0.9\n3 0 1 2\n' > atlas_other_surface/atlas.off

rm -f /tmp/follicle_noise.png /tmp/follicle_noise.exr

# Not bad: a uniform placement map (density 1, length 0.5) that grows hair on any mesh, so the
# accepted meshes of the catalogue show they really grow.
mk uniform
oiiotool --pattern constant:color=1,0.5,0 16x16 3 -d uint8 -o uniform/placement.png
style uniform '{
  "follicle_style": 1,
  "maps": { "placement": "placement.png" },
  "growth": { "max_density": 2, "max_length": 0.5, "segments": 4 }
}'
