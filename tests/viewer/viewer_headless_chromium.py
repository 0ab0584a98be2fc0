#!/usr/bin/python3
"""The arm-trace viewer page in a real browser: headless Chromium loads a page written by
`replan arm view` and must run it without an error and draw the robot.

    viewer_headless_chromium.py --replan BIN --chromium BIN --trace TRACE.json --work-dir DIR

Checks, each with its own Chromium run (a fresh profile in DIR):
  1. --dump-dom: the page marked itself ready (data-replan-viewer-ready on <html>, set after the
     first render) and its error box (#viewer-errors: uncaught errors, console.error, failed
     loads) is empty; the status line names a frame.
  2. --screenshot: the picture holds the robot, i.e. enough pixels of its orange links in the
     3D area (the overlays are left out: the legend has an orange dot).
  3. A page whose embedded trace is broken reports that in #viewer-errors and is not marked
     ready: the error capture that check 1 relies on works.
Standard library only (the PNG is decoded with zlib). Exits 0 on success, 1 with a message.
"""
import argparse
import html
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

TRACE_OPEN = '<script type="application/json" id="replan-trace">'
WIDTH, HEIGHT = 1024, 768


def fail(message):
    print("viewer_headless_chromium: FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def chromium(args, work, name, extra):
    """Runs headless Chromium on a page; returns (stdout, stderr)."""
    profile = os.path.join(work, "profile-" + name)
    shutil.rmtree(profile, ignore_errors=True)
    cmd = [args.chromium, "--headless", "--no-sandbox", "--disable-gpu",
           # WebGL without a GPU: Chromium's software renderer, which it no longer picks by itself.
           "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
           "--enable-logging=stderr", "--v=0", "--user-data-dir=" + profile,
           "--no-first-run", "--no-default-browser-check", "--disable-extensions",
           "--disable-background-networking", "--disable-component-update", "--mute-audio",
           # Offline: any host name fails to resolve, so a fetch the page tried would be an error.
           "--host-resolver-rules=MAP * ~NOTFOUND",
           "--window-size=%d,%d" % (WIDTH, HEIGHT), "--virtual-time-budget=3000"] + extra
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    except subprocess.TimeoutExpired:
        fail("chromium timed out (%s)" % name)
    if r.returncode != 0:
        fail("chromium exited %d (%s):\n%s" % (r.returncode, name, r.stderr[-4000:]))
    return r.stdout, r.stderr


def console_errors(stderr):
    """Uncaught exceptions in Chromium's log. (It logs every console message at one level, so
    console.error is caught by the page itself, into #viewer-errors.)"""
    return [line for line in stderr.splitlines() if "CONSOLE" in line and "Uncaught" in line]


def error_box(dom):
    m = re.search(r'<pre id="viewer-errors">(.*?)</pre>', dom, re.S)
    if not m:
        fail("the dumped DOM has no #viewer-errors element:\n" + dom[:2000])
    return html.unescape(m.group(1)).strip()


def is_ready(dom):
    m = re.search(r"<html[^>]*>", dom)
    return bool(m) and 'data-replan-viewer-ready="true"' in m.group(0)


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG, not interlaced."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        fail("%s: unsupported PNG (depth %d, colour type %d, interlace %d)" % (path, depth, colour, interlace))
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):  # undo the row filter (PNG spec, section 9)
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            upleft = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 255
            elif kind == 4:
                p = left + up - upleft
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - upleft)
                pred = left if pa <= pb and pa <= pc else (up if pb <= pc else upleft)
                line[i] = (line[i] + pred) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def robot_orange(rgb):
    """The robot's orange links (0xff8c1a) under the page's lights: red high, green between,
    blue low. The background, table (grey), box (blue), plan (green) and cloud (magenta) are not."""
    r, g, b = rgb
    return r > 120 and r - b > 90 and 0.3 * r < g < 0.85 * r


def main():
    parser = argparse.ArgumentParser()
    for name in ("replan", "chromium", "trace", "work-dir"):
        parser.add_argument("--" + name, required=True)
    args = parser.parse_args()
    work = os.path.abspath(args.work_dir)
    os.makedirs(work, exist_ok=True)
    page = os.path.join(work, "page.html")
    r = subprocess.run([args.replan, "arm", "view", args.trace, "--out", page],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail("replan arm view exited %d: %s" % (r.returncode, r.stderr))
    url = "file://" + page

    # 1. It runs: ready, no errors.
    dom, log = chromium(args, work, "dom", ["--dump-dom", url])
    errors = error_box(dom)
    if errors:
        fail("the page reported errors:\n" + errors)
    if console_errors(log):
        fail("chromium logged console errors:\n" + "\n".join(console_errors(log)))
    if not is_ready(dom):
        fail("the page never marked itself ready (no first render); chromium's log:\n" + log[-4000:])
    status = re.search(r'<div id="viewer-status"[^>]*>(.*?)</div>', dom, re.S)
    if not status or not re.search(r"frame \d+/\d+", status.group(1)):
        fail("the status line names no frame: " + (status.group(1) if status else "(missing)"))

    # 2. It draws the robot.
    shot = os.path.join(work, "page.png")
    if os.path.exists(shot):
        os.remove(shot)
    chromium(args, work, "shot", ["--screenshot=" + shot, url])
    if not os.path.exists(shot):
        fail("chromium wrote no screenshot")
    width, height, rows = read_png(shot)
    # The 3D area without the overlays: the title and legend at the top, the panel at the bottom.
    count = sum(1 for y in range(70, height - 110) for px in rows[y] if robot_orange(px))
    if count < 1500:
        fail("the screenshot (%s, %dx%d) shows too little of the robot: %d orange pixels"
             % (shot, width, height, count))

    # 3. A broken trace is reported, and the page is not marked ready.
    with open(page, encoding="utf-8") as f:
        text = f.read()
    start = text.index(TRACE_OPEN) + len(TRACE_OPEN)
    end = text.index("</script>", start)
    broken = os.path.join(work, "broken.html")
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text[:start] + '{"format": "replan-arm-trace"}' + text[end:])
    dom, _ = chromium(args, work, "broken", ["--dump-dom", "file://" + broken])
    errors = error_box(dom)
    if "robot" not in errors or is_ready(dom):
        fail("a broken trace was not reported (errors: %r, ready: %s)" % (errors, is_ready(dom)))

    print("viewer_headless_chromium: ok (%d robot pixels in %dx%d)" % (count, width, height))


if __name__ == "__main__":
    main()
