#!/usr/bin/env python3
"""Load test of `skinpose serve` on localhost: N /transfer requests from C clients at once.

Starts the server (port 0, the shipped model), posts SOURCE and REFERENCE as multipart
uploads, and reports p50/p99 latency, failures, and the server's resident memory (VmRSS)
after the first request, every 10 %, and at the end, so a leak shows as growth.
Usage: scripts/load_test_serve.py SOURCE REFERENCE [--requests N] [--clients C] [--threads T]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import threading
import time
import urllib.request
import uuid


def multipart(fields):
    boundary = uuid.uuid4().hex
    body = b""
    for name, (filename, content) in fields.items():
        body += f"--{boundary}\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{filename}\"\r\n\r\n".encode() + content + b"\r\n"
    return body + f"--{boundary}--\r\n".encode(), f"multipart/form-data; boundary={boundary}"


def rss_mb(pid):
    with open(f"/proc/{pid}/status") as status:
        return int(re.search(r"VmRSS:\s+(\d+)", status.read()).group(1)) / 1024


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("source")
    parser.add_argument("reference")
    parser.add_argument("--requests", type=int, default=100)
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--skinpose", default=os.environ.get("SKINPOSE", "build/apps/skinpose/skinpose"))
    args = parser.parse_args()
    server = subprocess.Popen([args.skinpose, "--threads", str(args.threads), "serve", "--port", "0"], stdout=subprocess.PIPE, text=True)
    try:
        banner = server.stdout.readline()
        found = re.search(r":(\d+) ", banner)
        if not found:
            print(f"load test: the server did not start ({banner.strip() or 'no output'})", file=sys.stderr)
            return 1
        port = int(found.group(1))
        body, content_type = multipart({name: (os.path.basename(path), open(path, "rb").read())
                                        for name, path in (("source", args.source), ("reference", args.reference))})

        def post():
            request = urllib.request.Request(f"http://127.0.0.1:{port}/transfer", data=body, headers={"Content-Type": content_type})
            started = time.perf_counter()
            with urllib.request.urlopen(request, timeout=300) as response:
                ok = response.status == 200 and response.read(4) == b"glTF"
            return time.perf_counter() - started, ok

        post()  # warm-up
        memory = [rss_mb(server.pid)]
        latencies, failures, lock, next_index = [], [0], threading.Lock(), [0]

        def client():
            while True:
                with lock:
                    if next_index[0] >= args.requests:
                        return
                    next_index[0] += 1
                    index = next_index[0]
                try:
                    seconds, ok = post()
                except Exception:
                    seconds, ok = 0.0, False
                with lock:
                    latencies.append(seconds)
                    failures[0] += not ok
                    if index % max(1, args.requests // 10) == 0:
                        memory.append(rss_mb(server.pid))

        started = time.perf_counter()
        clients = [threading.Thread(target=client) for _ in range(args.clients)]
        for thread in clients:
            thread.start()
        for thread in clients:
            thread.join()
        wall = time.perf_counter() - started
        latencies.sort()
        p99 = latencies[min(len(latencies) - 1, int(round(0.99 * (len(latencies) - 1))))]
        print(f"{args.requests} requests, {args.clients} clients, server --threads {args.threads}: "
              f"p50 {statistics.median(latencies) * 1000:.0f} ms, p99 {p99 * 1000:.0f} ms, "
              f"{args.requests / wall:.2f} requests/s, {failures[0]} failed")
        print("server RSS (MB) after warm-up, then every 10 %: " + " ".join(f"{m:.0f}" for m in memory))
        return 1 if failures[0] else 0
    finally:
        server.terminate()
        server.wait(timeout=30)


if __name__ == "__main__":
    sys.exit(main())
