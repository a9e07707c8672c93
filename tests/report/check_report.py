#!/usr/bin/env python3
"""Checks `symdyn report MODEL` in a real browser (Debian's headless Chromium, network off).

  browser MODEL [ARGS...]  writes the report, then checks that
      * the page fetches nothing (no external URL in a src, href, url() or @import);
      * its appendix is byte for byte `symdyn inspect MODEL --format latex`;
      * with --twice, a second run writes the same bytes;
      * with --regressor, `report --regressor` shows every formula of `inspect --base-parameters`;
      * every formula of `inspect --format latex` (extracted here, independently of the
        generator) is a formula of the page, in order;
      * in one Chromium run of the page with every <details> opened, driven over the DevTools
        protocol on a pipe (the live DOM after the load event, when the page's scripts have
        run), KaTeX typeset every formula: the number of .katex elements equals the number of
        formulas written (the page's .tex elements), and there is no .katex-error;
      * a screenshot (Page.captureScreenshot, the same run) of the top of the page is not
        blank: its pixels vary.
  bad-input MODEL          a missing KaTeX and bad --set values exit 2 with one error line.

Chromium is found as `chromium` (or $CHROMIUM). Without it the test is skipped (exit 77) on a
developer's machine, and fails when CI=true: scripts/test.sh installs it
(scripts/install-deps.sh --tests).
"""

import argparse
import base64
import html
import json
import os
import re
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

SKIP = 77


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def find_chromium():
    exe = os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    if exe:
        return exe
    msg = ("chromium is not installed; the report's browser tests need Debian's chromium "
           "(scripts/install-deps.sh --tests installs it)")
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        fail(msg + " (CI=true: not skipped)")
    print("SKIP: " + msg)
    sys.exit(SKIP)


def chromium_check(exe, url, png, width=1280, height=1400):
    """One headless run, network off, driven over the DevTools protocol on a pipe
    (--remote-debugging-pipe: commands on fd 3, replies on fd 4, NUL-terminated JSON): load `url`,
    wait for the load event (the page's scripts have run), count the .katex and .katex-error
    elements in the live DOM, and take a screenshot of the top of the page into `png`. A fresh
    profile per run (ctest runs tests in parallel). Returns {"katex", "errors", "rendered"}."""
    profile = tempfile.mkdtemp(prefix="symdyn-chromium-", dir=os.path.dirname(png))
    cmd_r, cmd_w = os.pipe()
    res_r, res_w = os.pipe()
    child = [os.dup(cmd_r), os.dup(res_w)]  # numbers above 4, so that dup2 onto 3 and 4 is safe
    os.close(cmd_r)
    os.close(res_w)

    def fds():
        os.dup2(child[0], 3)
        os.dup2(child[1], 4)

    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--disable-extensions", "--disable-dev-shm-usage", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--mute-audio", "--no-zygote",
           "--single-process", "--hide-scrollbars", "--remote-debugging-pipe",
           "--proxy-server=127.0.0.1:9", "--host-resolver-rules=MAP * ~NOTFOUND",
           "--user-data-dir=" + profile, "about:blank"]
    env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:")
    log_path = os.path.join(os.path.dirname(png), "chromium.log")
    log = open(log_path, "wb")
    proc = subprocess.Popen(cmd, preexec_fn=fds, pass_fds=(3, 4), stdout=log, stderr=log, env=env)
    log.close()
    for f in child:
        os.close(f)
    out = os.fdopen(cmd_w, "wb")
    deadline = time.time() + 240
    state = {"buf": b"", "id": 0}

    def send(method, params=None, session=None):
        state["id"] += 1
        msg = {"id": state["id"], "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        out.write(json.dumps(msg).encode() + b"\0")
        out.flush()
        return state["id"]

    def recv():
        while b"\0" not in state["buf"]:
            left = deadline - time.time()
            if left <= 0 or not select.select([res_r], [], [], left)[0]:
                raise RuntimeError("chromium did not answer within 240 s")
            chunk = os.read(res_r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe; see " + log_path)
            state["buf"] += chunk
        msg, state["buf"] = state["buf"].split(b"\0", 1)
        return json.loads(msg)

    def call(method, params=None, session=None):
        i = send(method, params, session)
        while True:
            m = recv()
            if m.get("id") == i:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m["result"]

    try:
        target = call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        call("Page.enable", session=session)
        call("Emulation.setDeviceMetricsOverride",
             {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
        send("Page.navigate", {"url": url}, session=session)
        while recv().get("method") != "Page.loadEventFired":
            pass
        probe = ("JSON.stringify({katex: document.querySelectorAll('.katex').length, "
                 "errors: Array.from(document.querySelectorAll('.katex-error')).map("
                 "function (e) { return [e.title, e.textContent.slice(0, 300)]; }), "
                 "rendered: document.documentElement.getAttribute('data-katex-rendered')})")
        result = call("Runtime.evaluate", {"expression": probe, "returnByValue": True}, session=session)
        shot = call("Page.captureScreenshot", {"format": "png"}, session=session)
        with open(png, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        try:
            call("Browser.close")
        except RuntimeError:
            pass
        proc.wait(timeout=60)
        return json.loads(result["result"]["value"])
    except RuntimeError as e:
        fail(str(e))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        out.close()
        os.close(res_r)
        shutil.rmtree(profile, ignore_errors=True)


def png_pixels(path):
    """(width, height, list of rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            if depth != 8 or color not in (2, 6):
                fail("unexpected PNG format (bit depth %d, colour type %d)" % (depth, color))
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


def check_not_blank(path):
    w, h, bpp, rows = png_pixels(path)
    n = s = s2 = dark = 0
    for line in rows:
        for x in range(0, len(line), bpp * 2):  # every other pixel is plenty
            v = (line[x] * 299 + line[x + 1] * 587 + line[x + 2] * 114) // 1000
            n += 1
            s += v
            s2 += v * v
            dark += v < 128
    mean = s / n
    var = s2 / n - mean * mean
    print("screenshot %s: %dx%d, mean %.1f, variance %.1f, dark pixels %.2f%%" %
          (path, w, h, mean, var, 100.0 * dark / n))
    if var < 100 or dark < n * 0.005:
        fail("the screenshot %s is blank (variance %.1f, %d dark of %d sampled pixels)" % (path, var, dark, n))


def inspect_formulas(latex):
    """Every formula of an inspect LaTeX fragment: align* blocks and $...$ in the text."""
    blocks, inline = [], []
    lines = latex.split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("%"):
            i += 1
            continue
        if line.startswith("\\begin{align*}"):
            j = i
            while not lines[j].startswith("\\end{align*}"):
                j += 1
            blocks.append("\n".join(lines[i:j + 1]))
            i = j + 1
            continue
        inline += [m for m in re.findall(r"(?<!\\)\$(.*?)(?<!\\)\$", line)]
        i += 1
    return blocks, inline


def inspect_in_order(latex):
    """The formulas of an inspect LaTeX fragment in the order they appear."""
    out, lines, i = [], latex.split("\n"), 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("\\begin{align*}"):
            j = i
            while not lines[j].startswith("\\end{align*}"):
                j += 1
            out.append("\n".join(lines[i:j + 1]))
            i = j + 1
            continue
        if not line.startswith("%"):
            out += re.findall(r"(?<!\\)\$(.*?)(?<!\\)\$", line)
        i += 1
    return out


def symdyn(cmd, args, **kw):
    return subprocess.run([cmd] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)


def browser(opts, model_args):
    chromium = find_chromium()
    work = opts.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    t0 = time.time()
    report_args = ["--regressor"] if opts.regressor else []
    r = symdyn(opts.symdyn, ["report"] + model_args + report_args + ["--out", os.path.join(work, "a"), "--quiet"])
    if r.returncode != 0:
        fail("symdyn report exited with %d: %s" % (r.returncode, r.stderr.decode()))
    t_report = time.time() - t0
    names = [f for f in os.listdir(os.path.join(work, "a")) if f.endswith(".html")]
    if len(names) != 1:
        fail("expected one .html file, got %s" % names)
    page_path = os.path.join(work, "a", names[0])
    page = open(page_path, encoding="utf-8").read()
    print("%s: %d bytes, written in %.2f s" % (page_path, len(page.encode()), t_report))

    # Offline: nothing the browser would fetch.
    for pat in [r"""(?:src|href)\s*=\s*["']?\s*(?:https?:|//|ftp:)""", r"""url\(\s*["']?\s*(?:https?:|//)""",
                r"@import", r"<link\b", r"<iframe\b", r"<script[^>]*\bsrc="]:
        m = re.search(pat, page, re.I)
        if m:
            fail("the page refers to an external resource: ...%s..." % page[max(0, m.start() - 60):m.end() + 60])
    if "url(fonts/" in page:
        fail("a KaTeX font is not inlined")

    # The appendix is inspect's LaTeX, byte for byte.
    r = symdyn(opts.symdyn, ["inspect"] + model_args + ["--format", "latex", "--quiet"])
    if r.returncode != 0:
        fail("symdyn inspect exited with %d" % r.returncode)
    latex = r.stdout.decode("utf-8")
    m = re.search(r'<pre class="latex" id="latex-source">(.*?)</pre>', page, re.S)
    if not m or html.unescape(m.group(1)) != latex:
        fail("the page's LaTeX source differs from `symdyn inspect --format latex`")

    # report --regressor: every grouping formula of `inspect --base-parameters` is on the page.
    if opts.regressor:
        r = symdyn(opts.symdyn, ["inspect"] + model_args + ["--base-parameters", "--format", "latex", "--quiet"])
        if r.returncode != 0:
            fail("symdyn inspect --base-parameters exited with %d" % r.returncode)
        rows = [row.strip().rstrip("\\").strip() for row in r.stdout.decode("utf-8").splitlines()
                if " &= " in row]
        if not rows:
            fail("inspect --base-parameters printed no formula")
        text = html.unescape(page)
        for row in rows:
            if row not in text:
                fail("the page lacks the base-parameter formula %s" % row)
        print("the %d base-parameter formulas of inspect --base-parameters are on the page" % len(rows))

    if opts.twice:
        r = symdyn(opts.symdyn, ["report"] + model_args + report_args + ["--out", os.path.join(work, "b"), "--quiet"])
        if r.returncode != 0 or open(os.path.join(work, "b", names[0]), "rb").read() != page.encode():
            fail("a second run wrote different bytes")
        print("second run: the same bytes")

    declared = int(re.search(r'<meta name="symdyn-formulas" content="(\d+)">', page).group(1))
    written = len(re.findall(r'<(?:span|div) class="tex(?: d)?">', page))
    if declared != written:
        fail("the page declares %d formulas but has %d" % (declared, written))

    # inspect's formulas (extracted here from `inspect --format latex`, independently of the
    # generator) are formulas of the page, in order: typesetting the page typesets them.
    blocks, inline = inspect_formulas(latex)
    formulas = [html.unescape(t) for t in re.findall(r'<(?:span|div) class="tex(?: d)?">(.*?)</(?:span|div)>', page, re.S)]
    k = 0
    ordered = inspect_in_order(latex)
    for want in ordered:
        while k < len(formulas) and formulas[k] != want:
            k += 1
        if k == len(formulas):
            fail("a formula of `inspect --format latex` is not on the page: %s" % want[:200])
        k += 1
    # Every <details> open, so that the page typesets the derivation at load too.
    check = page.replace("<details>", "<details open>")
    check_path = os.path.join(work, "check_" + names[0])
    open(check_path, "w", encoding="utf-8").write(check)
    expected = written

    # One run: the live DOM after the page's scripts ran, and a screenshot of the top of the page.
    png = os.path.join(work, names[0][:-5] + ".png")
    t0 = time.time()
    dom = chromium_check(chromium, "file://" + os.path.abspath(check_path), png)
    t_dom = time.time() - t0
    katex, errors = dom["katex"], dom["errors"]
    print("chromium: %.2f s; %d .katex elements for %d formulas (among them %d align* blocks and %d "
          "inline formulas of inspect --format latex), %d .katex-error" %
          (t_dom, katex, expected, len(blocks), len(inline), len(errors)))
    for title, tex in errors[:5]:
        print("  katex-error: %s\n    in: %s" % (title, tex), file=sys.stderr)
    if dom["rendered"] is None:
        fail("the page's script did not run")
    if errors:
        fail("%d formulas failed to typeset" % len(errors))
    if katex != expected:
        fail("%d .katex elements, expected %d" % (katex, expected))
    check_not_blank(png)
    print("OK")


def bad_input(opts, model_args):
    work = opts.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    cases = [
        ("KaTeX missing", ["report"] + model_args + ["--out", out], {"SYMDYN_KATEX_DIR": os.path.join(work, "nowhere")},
         r"katex\.min\.js: error: cannot read katex\.min\.js.*SYMDYN_KATEX_DIR"),
        ("--set of an unknown name", ["report"] + model_args + ["--out", out, "--set", "nosuch=1"], {},
         r"^--set: error: 'nosuch' is not a symbolic parameter"),
        ("--set without a number", ["report"] + model_args + ["--out", out, "--set", "m1=heavy"], {},
         r"^--set: error: 'm1=heavy' is not NAME=VALUE"),
        ("a missing model", ["report", os.path.join(work, "missing.yaml"), "--out", out], {}, r"error: "),
    ]
    for what, args, env, pattern in cases:
        r = symdyn(opts.symdyn, args, env=dict(os.environ, **env))
        err = r.stderr.decode()
        lines = err.strip().split("\n")
        print("%s: exit %d: %s" % (what, r.returncode, err.strip()))
        if r.returncode != 2 or len(lines) != 1 or not re.search(pattern, lines[0]) or r.stdout:
            fail("%s: expected exit 2 and one line matching %r" % (what, pattern))
        if os.path.exists(out) and os.listdir(out):
            fail("%s: something was written to %s" % (what, out))
    print("OK")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["browser", "bad-input"])
    ap.add_argument("--symdyn", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--twice", action="store_true")
    ap.add_argument("--regressor", action="store_true", help="report --regressor (base parameters)")
    opts, model_args = ap.parse_known_args()
    (browser if opts.mode == "browser" else bad_input)(opts, model_args)


if __name__ == "__main__":
    main()
