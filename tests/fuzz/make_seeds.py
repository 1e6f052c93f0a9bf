#!/usr/bin/env python3
"""Writes the glTF fuzz seed corpora: small valid and near-valid .gltf and .glb files.

Usage: make_seeds.py OUTDIR  ->  OUTDIR/fuzz_gltf_text/*.gltf, OUTDIR/fuzz_gltf_binary/*.glb
External URIs name the files the fuzz targets put in their scratch folder (buffer.bin, image.png)
and its traps (fifo.bin, dir.bin, escape.bin)."""
import base64, json, os, struct, sys, zlib


def png_2x2():
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes([255, 0, 0, 0, 255, 0]) for _ in range(2))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<3H", 0, 1, 2) + b"\0\0"
UVS = struct.pack("<6f", 0, 0, 1, 0, 0, 1)


def document(buffer_uri, data_len, extra=None):
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "children": [1]}, {"camera": 0, "translation": [0, 0, 3]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0,
                                                 "roughnessFactor": 0.5}, "normalTexture": {"index": 0}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9728}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6},
                        {"buffer": 0, "byteOffset": 44, "byteLength": 24}],
        "buffers": [{"byteLength": data_len}],
        "images": [{"uri": "data:image/png;base64," + base64.b64encode(png_2x2()).decode()}],
    }
    if buffer_uri is not None:
        doc["buffers"][0]["uri"] = buffer_uri
    if extra:
        extra(doc)
    return doc


def glb(doc, binary):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def main(out):
    data = TRIANGLE + INDICES + UVS
    embedded = "data:application/octet-stream;base64," + base64.b64encode(data).decode()

    def external_image(doc):
        doc["images"][0] = {"uri": "image.png"}

    def external_triangle(doc):
        doc["meshes"][0]["primitives"][0] = {"attributes": {"POSITION": 0}}
        doc["accessors"] = doc["accessors"][:1]
        doc["bufferViews"] = doc["bufferViews"][:1]
        doc["buffers"][0]["byteLength"] = 36

    def traps(doc):
        doc["buffers"].append({"uri": "fifo.bin", "byteLength": 4})
        doc["images"].append({"uri": "../escape.bin"})

    def view_image(doc):  # image from a bufferView of the BIN chunk
        doc["bufferViews"].append({"buffer": 0, "byteOffset": 68, "byteLength": len(png_2x2())})
        doc["images"][0] = {"bufferView": 3, "mimeType": "image/png"}

    def hierarchy(doc):
        doc["nodes"] = [{"children": [1], "rotation": [0, 0.38, 0, 0.92]}, {"children": [2], "scale": [2, 2, 2]},
                        {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}]

    texts = {
        "embedded.gltf": document(embedded, len(data)),
        "external_image.gltf": document(embedded, len(data), external_image),
        "external_buffer.gltf": document("buffer.bin", 36, lambda d: (external_triangle(d), external_image(d))),
        "traps.gltf": document(embedded, len(data), traps),
        "hierarchy.gltf": document(embedded, len(data), hierarchy),
    }
    os.makedirs(os.path.join(out, "fuzz_gltf_text"), exist_ok=True)
    for name, doc in texts.items():
        with open(os.path.join(out, "fuzz_gltf_text", name), "w") as f:
            json.dump(doc, f, indent=1)
    os.makedirs(os.path.join(out, "fuzz_gltf_binary"), exist_ok=True)
    with_png = data + png_2x2()
    binaries = {
        "triangle.glb": glb(document(None, len(data)), data),
        "view_image.glb": glb(document(None, len(with_png), view_image), with_png),
        "hierarchy.glb": glb(document(None, len(data), hierarchy), data),
    }
    for name, blob in binaries.items():
        with open(os.path.join(out, "fuzz_gltf_binary", name), "wb") as f:
            f.write(blob)


if __name__ == "__main__":
    main(sys.argv[1])
