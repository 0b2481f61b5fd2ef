#!/usr/bin/env python3
"""N keep-alive connections, each sending GET PATH again as soon as its answer
arrived, for SECONDS: prints how many connections got at least one answer
(wrk does not say), the requests answered, and the latency percentiles as this
client saw them. Loopback only.
Usage: keepalive_clients.py PORT PATH CONNECTIONS SECONDS"""
import asyncio
import sys
import time


async def client(port, path, end, latencies, counts, i):
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    req = f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode()
    try:
        while time.monotonic() < end:
            t0 = time.monotonic()
            writer.write(req)
            head = await reader.readuntil(b"\r\n\r\n")
            length = 0
            for line in head.split(b"\r\n"):
                if line.lower().startswith(b"content-length:"):
                    length = int(line.split(b":")[1])
            await reader.readexactly(length)
            latencies.append(time.monotonic() - t0)
            counts[i] += 1
            if b"connection: close" in head.lower():
                writer.close()
                reader, writer = await asyncio.open_connection("127.0.0.1", port)
    finally:
        writer.close()


async def main():
    port, path, n, seconds = int(sys.argv[1]), sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
    latencies, counts = [], [0] * n
    end = time.monotonic() + seconds
    results = await asyncio.gather(*(client(port, path, end, latencies, counts, i) for i in range(n)),
                                   return_exceptions=True)
    errors = [r for r in results if isinstance(r, Exception)]
    latencies.sort()
    pct = lambda p: latencies[min(len(latencies) - 1, int(p / 100 * (len(latencies) - 1)))] * 1e3 if latencies else 0
    print(f"connections {n}: answered {sum(1 for c in counts if c > 0)}/{n}, min per connection {min(counts)}, "
          f"requests {len(latencies)}, errors {len(errors)}, p50 {pct(50):.1f} ms p99 {pct(99):.1f} ms max {pct(100):.1f} ms")
    sys.exit(0 if all(c > 0 for c in counts) and not errors else 1)


asyncio.run(main())
