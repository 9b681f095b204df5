#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# browser.py URL SCREENSHOT.png [SECONDS]: opens the live view in headless Chromium (driven over
# the DevTools protocol on a pipe, no extra packages), waits until the page reports several
# frames drawn, saves a screenshot and prints the page's report as one JSON line. Exit 1 when
# the browser does not start or the page reports nothing in time: never a skip.
import base64, json, os, subprocess, sys, tempfile, time

url, shot = sys.argv[1], sys.argv[2]
budget = float(sys.argv[3]) if len(sys.argv) > 3 else 60
want_frames = 3

def fail(why):
    print("FAIL: " + why, flush=True)
    sys.exit(1)

profile = tempfile.mkdtemp(prefix="bilayer-chromium-")
to_browser_r, to_browser_w = os.pipe()
from_browser_r, from_browser_w = os.pipe()
# the protocol pipe is fds 3 (commands in) and 4 (answers out) of the browser
def child_fds():
    os.dup2(to_browser_r, 3)
    os.dup2(from_browser_w, 4)
try:
    browser = subprocess.Popen(
        ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--remote-debugging-pipe", "--no-first-run",
         "--user-data-dir=" + profile, "--window-size=1280,720", "about:blank"],
        pass_fds=(3, 4), preexec_fn=child_fds, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
except OSError as e:
    fail("chromium did not start: %s" % e)
os.close(to_browser_r)
os.close(from_browser_w)
deadline = time.monotonic() + budget
pending = b""
next_id = 0

def send(method, params=None, session=None):
    global next_id
    next_id += 1
    msg = {"id": next_id, "method": method, "params": params or {}}
    if session:
        msg["sessionId"] = session
    os.write(to_browser_w, json.dumps(msg).encode() + b"\0")
    return next_id

def receive(want_id):
    """The answer to command want_id (events in between are dropped)."""
    global pending
    import select
    while True:
        while b"\0" in pending:
            raw, pending = pending.split(b"\0", 1)
            msg = json.loads(raw)
            if msg.get("id") == want_id:
                if "error" in msg:
                    fail("DevTools: %s" % msg["error"])
                return msg.get("result", {})
        left = deadline - time.monotonic()
        if left <= 0:
            fail("the browser did not answer in %g s" % budget)
        ready, _, _ = select.select([from_browser_r], [], [], left)
        if ready:
            chunk = os.read(from_browser_r, 1 << 20)
            if not chunk:
                err = browser.stderr.read().decode(errors="replace")[-800:]
                fail("chromium exited (status %s): %s" % (browser.wait(), err))
            pending += chunk

def call(method, params=None, session=None):
    return receive(send(method, params, session))

try:
    target = call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    call("Page.enable", {}, session)
    call("Emulation.setDeviceMetricsOverride",
         {"width": 1280, "height": 720, "deviceScaleFactor": 1, "mobile": False}, session)
    call("Page.navigate", {"url": url}, session)
    report = None
    while time.monotonic() < deadline:
        got = call("Runtime.evaluate", {"expression": "JSON.stringify(report)",
                                        "returnByValue": True}, session)
        value = got.get("result", {}).get("value")
        if value:
            report = json.loads(value)
            if report.get("frames", 0) >= want_frames or report.get("error"):
                break
        time.sleep(0.25)
    if not report:
        fail("the page never reported (no report object)")
    png = call("Page.captureScreenshot", {"format": "png"}, session)["data"]
    with open(shot, "wb") as f:
        f.write(base64.b64decode(png))
    print(json.dumps(report), flush=True)
finally:
    try:
        call_id = send("Browser.close")
    except OSError:
        pass
    try:
        browser.wait(timeout=10)
    except subprocess.TimeoutExpired:
        browser.kill()
    subprocess.run(["rm", "-rf", profile])
