#!/usr/bin/env python3
"""Counts the RTPS DATA / DATA_FRAG submessages that one participant sent in a capture, split by
writer: builtin (discovery) or user entities. rtps_writes.py PCAP GUID_PREFIX_HEX -> one line
"datagrams N builtin_data B user_data U". Uses tshark's fields: per datagram the submessage ids
and the writer entity ids (the latter only on submessages that carry reader and writer ids,
which pairs them in order)."""
import subprocess
import sys

WITH_WRITER = {0x06, 0x07, 0x08, 0x12, 0x13, 0x15, 0x16}  # ACKNACK HB GAP NACK_FRAG HB_FRAG DATA DATA_FRAG
DATA = {0x15, 0x16}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: rtps_writes.py PCAP GUID_PREFIX_HEX")
    pcap, prefix = sys.argv[1], sys.argv[2].lower()
    colons = ":".join(prefix[i:i + 2] for i in range(0, len(prefix), 2))
    out = subprocess.run(
        ["tshark", "-r", pcap, "-Y", f"rtps.guidPrefix.src == {colons}", "-T", "fields",
         "-E", "occurrence=a", "-E", "aggregator=,", "-E", "separator=;",
         "-e", "rtps.sm.id", "-e", "rtps.sm.wrEntityId"],
        capture_output=True, text=True, check=True).stdout
    datagrams = builtin = user = 0
    for line in out.splitlines():
        if not line.strip():
            continue
        datagrams += 1
        ids_text, writers_text = (line.split(";") + [""])[:2]
        ids = [int(v, 0) for v in ids_text.split(",") if v]
        writers = [int(v, 0) for v in writers_text.split(",") if v]
        paired = [i for i in ids if i in WITH_WRITER]
        if len(paired) != len(writers):
            sys.exit(f"cannot pair submessages {ids} with writers {writers}")
        for sm, writer in zip(paired, writers):
            if sm not in DATA:
                continue
            # The entity kind's two top bits: 11 = builtin, 00 = user (RTPS 2.x 9.3.1.2).
            if (writer & 0xC0) == 0xC0:
                builtin += 1
            else:
                user += 1
    print(f"datagrams {datagrams} builtin_data {builtin} user_data {user}")


if __name__ == "__main__":
    main()
