#!/usr/bin/python3
"""drive.py: drives `bilayer -i` on a pseudo-terminal as a user would: typed lines, Tab, Ctrl-C.
   drive.py BILAYER SCRIPT.txt [args...]: each line of SCRIPT.txt is an action:
     send TEXT        types TEXT and Enter          tab TEXT    types TEXT, then Tab twice
     ctrl-c           sends the interrupt key        wait S      sleeps S seconds
     term             sends SIGTERM to bilayer       eof         sends Ctrl-D
     up               recalls the previous line (Up arrow) and runs it
     expect TEXT      waits (10 s at most) until TEXT has appeared since the last expect
   Prints the whole transcript; exits 1 when an expect fails, with the transcript so far."""
import os, pty, select, signal, sys, time

def main():
    binary, script, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(binary, [binary, "-i"] + args)
    out, mark = b"", 0
    def pump(timeout):
        nonlocal out
        end = time.time() + timeout
        while True:
            left = end - time.time()
            if left <= 0: return
            r, _, _ = select.select([fd], [], [], left)
            if not r: return
            try: data = os.read(fd, 65536)
            except OSError: return
            if not data: return
            out += data
    def fail(msg):
        sys.stdout.write(out.decode(errors="replace"))
        print("\nFAIL: " + msg)
        try: os.kill(pid, signal.SIGKILL)
        except ProcessLookupError: pass
        sys.exit(1)
    for line in open(script).read().splitlines():
        if not line.strip() or line.startswith("#"): continue
        cmd, _, arg = line.partition(" ")
        if cmd == "send": os.write(fd, arg.encode() + b"\r")
        elif cmd == "tab": os.write(fd, arg.encode() + b"\t\t")
        elif cmd == "ctrl-c": os.write(fd, b"\x03")
        elif cmd == "term": os.kill(pid, signal.SIGTERM)
        elif cmd == "eof": os.write(fd, b"\x04")
        elif cmd == "up": os.write(fd, b"\x1b[A\r")
        elif cmd == "wait": pump(float(arg))
        elif cmd == "expect":
            end = time.time() + 10
            while arg.encode() not in out[mark:] and time.time() < end: pump(0.1)
            if arg.encode() not in out[mark:]: fail("did not see %r" % arg)
            mark = out.index(arg.encode(), mark) + len(arg)
        else: fail("unknown action " + cmd)
        pump(0.05)
    end = time.time() + 10
    status = None
    while time.time() < end:
        pump(0.1)
        p, st = os.waitpid(pid, os.WNOHANG)
        if p: status = os.waitstatus_to_exitcode(st); break
    pump(0.2)
    sys.stdout.write(out.decode(errors="replace"))
    if status is None: fail("bilayer did not exit")
    print("\nexit status %d" % status)
    sys.exit(0 if status in (0, 130) else 1)

main()
