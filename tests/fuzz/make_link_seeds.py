#!/usr/bin/env python3
"""Writes the seed corpora of vda5050_message and link_frame from the VDA 5050 messages below and the
real vehicle state in tests/data/vda5050 (run once; the seeds are committed). A link seed is every byte a
client sends: the HTTP upgrade, then WebSocket frames (RFC 6455) carrying {"topic", "message"}."""
import json
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
corpus = os.path.join(here, "corpus")
header = {"headerId": 7, "timestamp": "2026-11-03T08:14:22.31Z", "version": "2.0.0",
          "manufacturer": "acme", "serialNumber": "r1"}
with open(os.path.join(here, "..", "data", "vda5050", "state_amr_2.0.json")) as f:
    state = json.load(f)
messages = {
    "state": ("uagv/v2/acme-robotics/amr-007/state", state),
    "connection": ("uagv/v2/acme/r1/connection", dict(header, connectionState="ONLINE")),
    "connection_broken": ("uagv/v2/acme/r1/connection", dict(header, connectionState="CONNECTIONBROKEN")),
    "visualization": ("uagv/v2/acme/r1/visualization", dict(
        header, agvPosition={"x": 12.5, "y": -3.25, "theta": 1.57, "mapId": "icu", "positionInitialized": True,
                             "localizationScore": 0.9, "deviationRange": 0.1},
        velocity={"vx": 0.5, "vy": 0.0, "omega": 0.1})),
    "instant_actions": ("uagv/v2/acme/r1/instantActions", dict(header, actions=[
        {"actionType": "cancelOrder", "actionId": "a1", "blockingType": "NONE"}])),
}

os.makedirs(os.path.join(corpus, "vda5050_message"), exist_ok=True)
os.makedirs(os.path.join(corpus, "link_frame"), exist_ok=True)
for name, (topic, message) in messages.items():
    with open(os.path.join(corpus, "vda5050_message", name + ".txt"), "wb") as f:
        f.write(topic.encode() + b"\n" + json.dumps(message, separators=(",", ":")).encode())

handshake = (b"GET /?token=fuzz HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
             b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")


def frame(opcode, payload, fin=True, masked=True):
    first = (0x80 if fin else 0) | opcode
    n = len(payload)
    mask_bit = 0x80 if masked else 0
    if n < 126:
        head = struct.pack("!BB", first, mask_bit | n)
    elif n < 65536:
        head = struct.pack("!BBH", first, mask_bit | 126, n)
    else:
        head = struct.pack("!BBQ", first, mask_bit | 127, n)
    if not masked:
        return head + payload
    key = b"\x37\xfa\x21\x3d"
    return head + key + bytes(b ^ key[i % 4] for i, b in enumerate(payload))


def envelope(name):
    topic, message = messages[name]
    return json.dumps({"topic": topic, "message": message}, separators=(",", ":")).encode()


close = frame(0x8, struct.pack("!H", 1000) + b"bye")
seeds = {
    "state": handshake + frame(0x1, envelope("state")) + close,
    "connection_then_visualization": handshake + frame(0x1, envelope("connection")) +
                                     frame(0x1, envelope("visualization")),
    "token_then_state": handshake + frame(0x1, b'{"token":"fuzz"}') + frame(0x1, envelope("connection")),
    "fragmented_with_ping": handshake + frame(0x1, envelope("visualization")[:40], fin=False) +
                            frame(0x9, b"ping") + frame(0x0, envelope("visualization")[40:]),
    "unmasked": handshake + frame(0x1, envelope("connection"), masked=False),
    "binary_and_not_json": handshake + frame(0x2, b"\x00\x01\x02") + frame(0x1, b"{not json") +
                           frame(0x1, b'{"topic":"uagv/v2/acme/r1/state","message":[]}'),
    "signed_off": handshake + frame(0x1, envelope("connection")) + frame(0x1, envelope("connection_broken")) +
                  close,
}
for name, data in seeds.items():
    with open(os.path.join(corpus, "link_frame", name + ".bin"), "wb") as f:
        f.write(data)
