"""`brepscope report` in a real browser (Debian's headless Chromium through chromedriver): the
page loads from disk with no console error, draws the part, lists what `complexity --json`
lists, selects and frames an item when its row is clicked, and repaints on a mode switch.
Skipped, saying so, only where Chromium cannot start."""

import json
import os
import pathlib
import subprocess
import time

import pytest

SOURCE = pathlib.Path(os.environ.get("BREPSCOPE_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
FIXTURES = SOURCE / "fixtures" / "step"
CORPUS = SOURCE.parent / "shared" / "corpus" / "step"
EXE = os.environ.get("BREPSCOPE_EXE", "brepscope")
SELECTED = 0xffd000


def run(*args):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError as e:
        pytest.skip(f"BROWSER SKIPPED: selenium is not installed ({e})")
    options = webdriver.ChromeOptions()
    options.binary_location = os.environ.get("BREPSCOPE_CHROMIUM", "/usr/bin/chromium")
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
              "--window-size=1400,900", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
              "--allow-file-access-from-files"):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        driver = webdriver.Chrome(service=Service(os.environ.get("BREPSCOPE_CHROMEDRIVER",
                                                                 "/usr/bin/chromedriver")),
                                  options=options)
    except Exception as e:  # no browser, or one that cannot start here
        pytest.skip(f"BROWSER SKIPPED: Chromium cannot start ({type(e).__name__}: {e})")
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def open_report(browser, page):
    browser.get(page.resolve().as_uri())
    for _ in range(1200):  # a minute: a loaded machine is slow, not wrong
        if browser.execute_script("return !!(window.brepscope && window.brepscope.ready)"):
            break
        time.sleep(0.05)
    else:
        raise AssertionError("the page never became ready: " + str(browser.get_log("browser")))
    return browser.execute_script("return window.brepscope.firstFrameMs()")


def console_errors(browser):
    return [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]


def view_faces(data, view_ids):
    column = data["geometry"]["view"]["faces"]
    out = set()
    for k in view_ids:
        out.update(column[k] if isinstance(column[k], list) else [column[k]])
    return sorted(out)


def page_data(browser):
    return browser.execute_script(
        "return JSON.parse(document.getElementById('brepscope-data').textContent)")


KINDS = ["small_edges", "small_faces", "close_loops", "bad_angles", "bad_definitions",
         "blend_groups", "tangential_intersections"]


def check_page(browser, step, page, element_size):
    first_frame = open_report(browser, page)
    assert console_errors(browser) == []
    painted = browser.execute_script("return window.brepscope.paintedPixels()")
    assert painted > 5000, painted  # a blank canvas has none
    cx = json.loads(run("complexity", step, "--element-size", element_size, "--json",
                        "--all").stdout)
    for s in cx["solids"]:
        i = s["index"]
        shown = browser.find_element("css selector", f'[data-c="{i}"]').text
        assert float(shown) == pytest.approx(s["C"], rel=1e-5)
        for k in KINDS:
            rows = browser.find_elements("css selector", f'.row[data-solid="{i}"][data-kind="{k}"]')
            assert len(rows) == len(s["items"][k]), k
            count = browser.find_element("css selector", f'[data-count="{i}:{k}"]').text
            assert int(count) == s["negative"][k]
    return first_frame, cx


def test_fixture_report(browser, tmp_path):
    step = FIXTURES / "brick_two_blends.step"
    page = tmp_path / "brick.html"
    done = run("report", step, "-o", page, "--element-size", "2")
    assert done.returncode == 0, done.stderr
    _, cx = check_page(browser, step, page, "2")
    blends = cx["solids"][0]["items"]["blend_groups"]
    assert len(blends) == 2
    data = page_data(browser)
    b = browser.execute_script
    # A row clicked selects its item's faces (the view's faces as the file's) and paints them.
    assert b("return window.brepscope.selected()") is None
    before = b("return window.brepscope.pictureHash()")
    rows = browser.find_elements("css selector", '.row[data-kind="blend_groups"]')
    rows[1].click()
    sel = b("return window.brepscope.selected()")
    assert sel["kind"] == "blend_groups" and sel["index"] == 1
    assert sel["faces"] == view_faces(data, blends[1]["faces"])
    assert b(f"return window.brepscope.faceColour(0, {sel['faces'][0]})") == SELECTED
    assert b("return window.brepscope.mode()") == "blend_groups"
    assert b("return window.brepscope.pictureHash()") != before
    rows[0].click()
    assert b("return window.brepscope.selected()")["faces"] == view_faces(data, blends[0]["faces"])
    # Every mode paints something else.
    hashes = {}
    for m in b("return window.brepscope.modes()"):
        b(f"window.brepscope.setMode('{m}')")
        hashes[m] = b("return window.brepscope.pictureHash()")
    assert hashes["surface"] != hashes["class"] != hashes["sweep"]
    assert hashes["blend_groups"] != hashes["small_edges"]
    assert console_errors(browser) == []


def test_cyclic_part_draws_its_cut_planes(browser, tmp_path):
    step = FIXTURES / "flange_7.step"
    page = tmp_path / "flange.html"
    assert run("report", step, "-o", page, "--element-size", "2").returncode == 0
    check_page(browser, step, page, "2")
    b = browser.execute_script
    b("window.brepscope.setMode('class')")
    by_class = b("return window.brepscope.pictureHash()")
    browser.find_element("css selector", '.row[data-kind="pattern"]').click()
    assert b("return window.brepscope.mode()") == "cyclic"
    sym = json.loads(run("symmetry", step, "--json").stdout)["solids"][0]
    data = page_data(browser)
    assert b("return window.brepscope.selected()")["faces"] == \
        view_faces(data, sym["patterns"][0]["instances"][0])
    assert b("return window.brepscope.pictureHash()") != by_class
    assert console_errors(browser) == []


def test_cyclic_part_draws_its_sector(browser, tmp_path):
    step = FIXTURES / "blade_hub_17.step"
    page = tmp_path / "hub.html"
    assert run("report", step, "-o", page, "--element-size", "2").returncode == 0
    check_page(browser, step, page, "2")
    b = browser.execute_script
    # The sector the page draws is the one `brepscope sector` cuts.
    cut = json.loads(run("sector", step, "-o", tmp_path / "hub.sector.step", "--json").stdout)
    shown = b("return window.brepscope.sector()")
    assert shown["order"] == cut["order"] == 17
    assert shown["repeats"] is True and shown["valid"] is True
    assert shown["span_deg"] == pytest.approx(cut["wedge"]["span_deg"], abs=1e-4)
    assert shown["start_deg"] == pytest.approx(cut["wedge"]["start_deg"], abs=1e-4)
    assert 0 < shown["cut_from"] < shown["triangles"]
    b("window.brepscope.setMode('class')")
    whole = b("return window.brepscope.pictureHash()")
    painted_whole = b("return window.brepscope.paintedPixels()")
    b("window.brepscope.setMode('sector')")
    assert b("return window.brepscope.mode()") == "sector"
    assert b("return window.brepscope.pictureHash()") != whole
    # A seventeenth of the part, drawn solid, with the rest as edges only: fewer pixels.
    assert 0 < b("return window.brepscope.paintedPixels()") < painted_whole
    legend = browser.find_element("css selector", "#legend").text
    assert "1 of 17" in legend
    assert console_errors(browser) == []


def test_part_without_sector_says_why(browser, tmp_path):
    step = FIXTURES / "cube.step"
    page = tmp_path / "cube.html"
    assert run("report", step, "-o", page, "--element-size", "2").returncode == 0
    check_page(browser, step, page, "2")
    b = browser.execute_script
    assert "no dominant axis" in b("return window.brepscope.sector()")["problem"]
    b("window.brepscope.setMode('sector')")
    assert "no sector" in browser.find_element("css selector", "#legend").text
    assert console_errors(browser) == []


@pytest.mark.skipif(not CORPUS.exists(), reason="../shared/corpus is absent")
def test_corpus_part_size_and_first_frame(browser, tmp_path):
    step = CORPUS / "nist_ctc_02_asme1_ap203.stp"
    page = tmp_path / "ctc_02.html"
    done = run("report", step, "-o", page)
    assert done.returncode in (0, 3), done.stderr
    size = page.stat().st_size
    assert size <= 5 * 1024 * 1024, size
    first_frame, _ = check_page(browser, step, page,
                                str(json.loads(run("analyze", step, "--json").stdout)
                                    ["complexity"]["element_size"]))
    # The first frame's time is a figure for the notes, not a pass mark: a test that times
    # itself fails on a loaded machine (it did beside a sanitizer build).
    print(f"ctc_02 report: {size / 1e6:.2f} MB, first frame {first_frame:.0f} ms")
    assert first_frame > 0


def test_index_of_several_files(browser, tmp_path):
    out = tmp_path / "reports"
    files = [FIXTURES / "cube.step", FIXTURES / "flange_7.step", FIXTURES / "brick_two_blends.step"]
    done = run("report", *files, "-o", out, "--element-size", "2")
    assert done.returncode == 0, done.stderr
    for f in files:
        assert (out / (f.stem + ".html")).exists()
    browser.get((out / "index.html").resolve().as_uri())
    assert console_errors(browser) == []
    assert browser.title == "brepscope report: 3 files"
    assert browser.find_element("css selector", "h1").text == "brepscope report: 3 files"
    b = browser.execute_script
    assert b("return window.brepscopeIndex.column(0)") == [str(f) for f in files]
    faces = lambda: [int(x) for x in b("return window.brepscopeIndex.column(3)")]
    header = browser.find_elements("css selector", "#files th")[3]
    header.click()
    assert faces() == sorted(faces())
    header.click()
    assert faces() == sorted(faces(), reverse=True)
    assert browser.find_element("css selector", "#histogram svg")
    links = browser.find_elements("css selector", "#files a")
    assert sorted(l.get_attribute("href").rsplit("/", 1)[1] for l in links) == \
        sorted(f.stem + ".html" for f in files)


def test_the_same_file_gives_the_same_page(tmp_path):
    step = FIXTURES / "blade_hub_5.step"
    a, b = tmp_path / "a.html", tmp_path / "b.html"
    assert run("report", step, "-o", a).returncode == 0
    assert run("report", step, "-o", b).returncode == 0
    assert a.read_bytes() == b.read_bytes()


def test_missing_three_js_is_a_clear_error(tmp_path):
    done = run("report", FIXTURES / "cube.step", "-o", tmp_path / "x.html", "--three",
               tmp_path / "nowhere")
    assert done.returncode == 1
    assert "libjs-three" in done.stderr
    assert not (tmp_path / "x.html").exists()


def page_json(page):
    text = page.read_text()
    start = text.index('<script id="brepscope-data" type="application/json">')
    start = text.index(">", start) + 1
    return json.loads(text[start:text.index("</script>", start)].replace("<\\/", "</"))


def test_page_geometry_is_the_part(tmp_path):
    """The page's blobs decode to a mesh of the part: its area is the solid's area to the
    mesh's chordal deviation, its box the solid's box (no browser needed)."""
    import base64

    import numpy as np

    step = FIXTURES / "flange_7.step"
    page = tmp_path / "flange.html"
    assert run("report", step, "-o", page, "--element-size", "2").returncode == 0
    data = page_json(page)
    g, solid = data["geometry"], data["analysis"]["info"]["solids"][0]
    F = g["faces"]
    pos = np.frombuffer(base64.b64decode(F["p"]), dtype="<u2").reshape(-1, 3)
    idx = np.frombuffer(base64.b64decode(F["i"]), dtype="<u4" if F["wide"] else "<u2")
    assert len(idx) == 3 * sum(F["triangles"]) and len(pos) == sum(F["vertices"])
    assert len(F["id"]) == solid["faces"]
    points = np.array(g["origin"]) + pos / 65535.0 * np.array(g["size"])
    area, v, t = 0.0, 0, 0
    for nv, nt in zip(F["vertices"], F["triangles"]):
        tri = idx[3 * t: 3 * (t + nt)].reshape(-1, 3)
        assert tri.max() < nv  # local indices stay within their face
        p = points[v: v + nv]
        a, b, c = p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]
        area += 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
        v, t = v + nv, t + nt
    assert area == pytest.approx(solid["area"], rel=2e-3)
    lo, hi = np.array(solid["bbox"][:3]), np.array(solid["bbox"][3:])
    assert np.allclose(points.min(axis=0), lo, atol=1e-3 * np.linalg.norm(hi - lo))
    assert np.allclose(points.max(axis=0), hi, atol=1e-3 * np.linalg.norm(hi - lo))
    assert {F["surface_kinds"][k] for k in F["surface"]} == {"plane", "cylinder"}


@pytest.mark.skipif(not CORPUS.exists(), reason="../shared/corpus is absent")
def test_assembly_solids_at_their_placements(browser, tmp_path):
    """An assembly (18 placed solids of 5 parts): a solid list, each solid drawn where its
    placement puts it (info's placed box)."""
    import numpy as np

    step = CORPUS / "as1-oc-214.stp"
    page = tmp_path / "as1.html"
    assert run("report", step, "-o", page).returncode == 0
    data = page_json(page)
    info = data["analysis"]["info"]
    solids = data["geometry"]["solids"]
    assert len(solids) == len(info["solids"]) == 18
    open_report(browser, page)
    assert console_errors(browser) == []
    assert len(browser.find_elements("css selector", '.row[data-kind="solid"]')) == 18
    drawn, aligned = [], 0
    for s, i in zip(solids, info["solids"]):
        box = np.array(browser.execute_script(f"return window.brepscope.solidBox({s['index']})"))
        # info's bbox is the definition's box with its corners placed: the drawn solid lies
        # inside it, and fills it where the rotation is a quarter-turn one.
        want = np.array(i["bbox"], dtype=float)
        size = np.linalg.norm(want[3:] - want[:3])
        assert (box[:3] >= want[:3] - 1e-3 * size).all() and (box[3:] <= want[3:] + 1e-3 * size).all()
        rotation = np.array(s["matrix"]).reshape(4, 4).T[:3, :3]  # column-major
        if np.allclose(np.abs(rotation), np.round(np.abs(rotation)), atol=1e-9):
            aligned += 1
            assert np.allclose(box, want, atol=1e-3 * size)
        drawn.append(tuple(np.round(box, 3)))
    assert aligned > 0
    assert len(set(drawn)) == 18  # every placement somewhere else
