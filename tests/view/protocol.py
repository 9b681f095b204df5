#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# protocol.py PORT PARTICLES PID: the live view's HTTP face against a running view: frames arrive in
# order on the event stream and as /frame; every malformed, oversized, cross-site or writing
# request is refused with its status; streams opened and dropped at once, and more watchers than
# allowed, leave the stream working. Prints one line per check; exit 1 on the first failure.
import json, socket, sys, time

port, particles, pid = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
host = "127.0.0.1:%d" % port
fails = 0

def check(ok, what):
    global fails
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    fails += not ok

def raw(data, timeout=5):
    """Sends data as is, returns the status line's code (0: the server closed without one)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    try:
        s.sendall(data)
        reply = b""
        while b"\r\n" not in reply:
            chunk = s.recv(4096)
            if not chunk:
                break
            reply += chunk
    except (ConnectionResetError, BrokenPipeError, socket.timeout):
        reply = b""
    finally:
        s.close()
    parts = reply.split(b" ", 2)
    return int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0

def get(path, extra=b"", h=host):
    return raw(b"GET " + path + b" HTTP/1.1\r\nHost: " + h.encode() + b"\r\n" + extra +
               b"Connection: close\r\n\r\n")

def body(path):
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    s.sendall(b"GET " + path + b" HTTP/1.1\r\nHost: " + host.encode() + b"\r\nConnection: close\r\n\r\n")
    data = b""
    while True:
        chunk = s.recv(1 << 16)
        if not chunk:
            break
        data += chunk
    s.close()
    head, _, rest = data.partition(b"\r\n\r\n")
    return head, rest

def events(count, timeout=20):
    """The first count frames of one event stream."""
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.sendall(b"GET /events HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n")
    data, frames = b"", []
    deadline = time.monotonic() + timeout
    while len(frames) < count and time.monotonic() < deadline:
        chunk = s.recv(1 << 16)
        if not chunk:
            break
        data += chunk
        # chunked transfer: take the data lines, whatever the chunk boundaries
        while b"\n\n" in data:
            event, data = data.split(b"\n\n", 1)
            for line in event.split(b"\n"):
                k = line.find(b"data: ")
                if k >= 0:
                    text = line[k + 6:]
                    frames.append(text)
    s.close()
    return frames

# the page and its scripts
head, page = body(b"/")
check(b"200 OK" in head and b"EventSource" in page, "GET / serves the page")
check(b"X-Content-Type-Options: nosniff" in head and b"Content-Security-Policy: default-src 'self'" in head,
      "the page's headers: nosniff, a Content-Security-Policy of this origin only")
check(get(b"/three.min.js") == 200 and get(b"/OrbitControls.js") == 200, "three.js and OrbitControls from libjs-three")

# frames: parsed, the right count, in order, the run advancing
head, frame = body(b"/frame")
f = json.loads(frame)
check(f["particles"] == particles and len(f["xyz"]) == 3 * particles and len(f["species_of"]) == particles,
      "/frame: %d particles, %d coordinates" % (f["particles"], len(f["xyz"])))
got = events(4)
try:
    stream = [json.loads(x) for x in got]
except ValueError as e:
    stream = []
    print("      unparsable frame: %s" % e)
seqs = [x["seq"] for x in stream]
times = [x["time"] for x in stream]
check(len(stream) == 4 and seqs == sorted(seqs) and times[-1] > times[0],
      "event stream: 4 frames, seq %s, t %s" % (seqs, times))

# refused before anything reaches a frame
cases = [
    ("POST", b"POST / HTTP/1.1\r\nHost: " + host.encode() + b"\r\nContent-Length: 5\r\n\r\nhello", 405),
    ("PUT", b"PUT /frame HTTP/1.1\r\nHost: " + host.encode() + b"\r\nContent-Length: 0\r\n\r\n", 405),
    ("DELETE", b"DELETE / HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n", 405),
    ("a foreign Host (DNS rebinding)", b"GET /frame HTTP/1.1\r\nHost: evil.example:%d\r\n\r\n" % port, 403),
    ("no Host (HTTP/1.0)", b"GET /frame HTTP/1.0\r\n\r\n", 403),
    ("no Host (HTTP/1.1)", b"GET /frame HTTP/1.1\r\n\r\n", 403),
    ("unknown path", b"GET /../../etc/passwd HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n", 404),
    ("a 300-byte path", b"GET /" + b"a" * 300 + b" HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n", 414),
    ("a 64 KiB path", b"GET /" + b"a" * 65536 + b" HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n", 414),
    ("a 32 KiB header", b"GET / HTTP/1.1\r\nHost: " + host.encode() + b"\r\nX-Big: " + b"b" * 32768 + b"\r\n\r\n", 431),
    ("a GET with a body", b"GET /frame HTTP/1.1\r\nHost: " + host.encode() + b"\r\nContent-Length: 4\r\n\r\nbody", 400),
    ("a path cut at a NUL: the page", b"GET /\x00/etc HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n", 200),
    ("a chunked GET", b"GET /frame HTTP/1.1\r\nHost: " + host.encode() + b"\r\nTransfer-Encoding: chunked\r\n\r\n4\r\nbody\r\n0\r\n\r\n", 400),
    ("a bad version", b"GET / HTTP/9.9\r\nHost: " + host.encode() + b"\r\n\r\n", 505),
    ("a header without a colon", b"GET / HTTP/1.1\r\nHost: " + host.encode() + b"\r\nnocolon\r\n\r\n", 400),
]
for what, data, want in cases:
    code = raw(data)
    check(code == want, "%s -> %d (want %d)" % (what, code, want))
# bytes that are no request line: libmicrohttpd drops the connection without a word
for junk in (b"\x00\xff\xfe garbage\r\n\r\n", b"\r\n" * 5000, bytes(range(256)) * 64):
    code = raw(junk)
    check(code in (0, 400), "%d bytes of junk -> %s" % (len(junk), code or "closed"))

# watchers that come and go at once, then more than the server takes
for k in range(20):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.sendall(b"GET /events HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n")
    s.close()
def watchers_become(n, timeout=10):
    """Waits until the frames count n watchers (the dropped ones are found at a write)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        seen = json.loads(body(b"/status")[1])["watchers"]
        if seen == n:
            return seen
        time.sleep(0.2)
    return seen
seen = watchers_become(0)
check(seen == 0, "20 streams dropped at once: watchers back to %d" % seen)
held = []
for k in range(8):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.sendall(b"GET /events HTTP/1.1\r\nHost: " + host.encode() + b"\r\n\r\n")
    held.append(s)
seen = watchers_become(8)
code = get(b"/events")
check(seen == 8 and code == 503, "%d watchers, a ninth -> %d (want 503)" % (seen, code))
for s in held:
    s.close()
seen = watchers_become(0)
check(seen == 0, "8 watchers gone: watchers back to %d" % seen)
after = events(2)
check(len(after) == 2 and json.loads(after[-1])["time"] > times[-1],
      "after %d streams dropped: the stream goes on (t = %s)" % (28, [json.loads(x)["time"] for x in after]))
# the frames' CPU budget: at most 2 % of the simulation thread (the main thread of PID here),
# within /proc's 10 ms resolution and the first frame (made when the view opened)
with open("/proc/%d/task/%d/stat" % (pid, pid)) as f:
    fields = f.read().rsplit(")", 1)[1].split()
main_cpu = (int(fields[11]) + int(fields[12])) / 100
status = json.loads(body(b"/status")[1])
check(status["making_seconds"] <= 0.02 * main_cpu + 0.01,
      "making %d frames took %.4f s of the simulation thread's %.2f s of CPU (%.2f %%, budget 2 %%)"
      % (status["frames"], status["making_seconds"], main_cpu, 100 * status["making_seconds"] / main_cpu))
print("%d failed" % fails)
sys.exit(1 if fails else 0)
