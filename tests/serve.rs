//! `blk serve` (docs/serve.md): the page's answers over HTTP, the loopback
//! rule, and the page itself in a real browser (Debian chromium driven by
//! playwright-core from `web/`, both installed by scripts/ci/install-deps.sh;
//! `BLK_SKIP_BROWSER=1` skips the browser part, loudly). Screenshots go to
//! `target/web-artefacts/`.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A running `blk serve`, stopped when dropped.
struct Server {
    child: Child,
    port: u16,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn serve(file: &Path) -> Server {
    start("serve", file)
}

/// `blk serve` or `blk view` on any free port.
fn start(command: &str, file: &Path) -> Server {
    let mut child = common::blk()
        .args([command, "--port", "0"])
        .arg(file)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("blk serve");
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("stdout"))
        .read_line(&mut line)
        .expect("address line");
    let port = line
        .split("127.0.0.1:")
        .nth(1)
        .and_then(|r| r.split('/').next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no address in {line:?}"));
    Server { child, port }
}

/// One HTTP/1.0 request: the body comes whole, not chunked, and the
/// connection closes after it.
fn http(port: u16, method: &str, path: &str, host: &str, body: &str) -> (u16, String) {
    let (status, body) = http_bytes(port, method, path, host, "", body);
    (status, String::from_utf8(body).expect("a text answer"))
}

/// [`http`] with more header lines (each ending in CRLF), the answer as
/// bytes.
fn http_bytes(
    port: u16,
    method: &str,
    path: &str,
    host: &str,
    headers: &str,
    body: &str,
) -> (u16, Vec<u8>) {
    let mut s = TcpStream::connect(("127.0.0.1", port)).expect("connect");
    write!(
        s,
        "{method} {path} HTTP/1.0\r\nHost: {host}\r\n{headers}Connection: close\r\nContent-Length: {}\r\n\r\n{body}",
        body.len()
    )
    .expect("request");
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).expect("response");
    let status = String::from_utf8_lossy(&raw[9..12])
        .parse()
        .expect("status");
    let start = raw
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .map_or(raw.len(), |i| i + 4);
    (status, raw[start..].to_vec())
}

/// The channel script with its module, in a scratch folder.
fn channel_copy(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir.join("lib")).expect("lib");
    std::fs::copy(
        Path::new(ROOT).join("scripts/lib/columns.blk"),
        dir.join("lib/columns.blk"),
    )
    .expect("module");
    let file = dir.join("channel_loop.blk");
    std::fs::copy(Path::new(ROOT).join("scripts/channel_loop.blk"), &file).expect("script");
    file
}

/// The node count `blk run` reports for the script's network.
fn nodes_by_blk_run(file: &Path, set: &[&str]) -> usize {
    let out = common::scratch("serve-run");
    let mut c = common::blk();
    c.arg("run").arg(file).arg("--out").arg(out.path());
    for s in set {
        c.args(["--set", s]);
    }
    let o = c.output().expect("blk run");
    assert!(o.status.success(), "{}", common::stderr(&o));
    wrote_nodes(&common::stdout(&o), "channel_loop.vtu") as usize
}

/// The node count of blk's `wrote FILE (N nodes, …)` line for `file`.
fn wrote_nodes(text: &str, file: &str) -> u64 {
    let head = format!("wrote {file} (");
    let line = text
        .lines()
        .find(|l| l.starts_with(&head))
        .expect("wrote line");
    line[head.len()..]
        .split(' ')
        .next()
        .expect("count")
        .replace(',', "")
        .parse()
        .expect("number")
}

#[test]
fn the_server_answers_with_pictures_and_diagnostics_and_only_on_loopback() {
    let dir = common::scratch("serve-http");
    let file = channel_copy(dir.path());
    let want = nodes_by_blk_run(&file, &[]);
    let server = serve(&file);
    let (status, page) = http(server.port, "GET", "/", "127.0.0.1", "");
    assert_eq!(status, 200);
    assert!(page.contains("<script src=\"/editor.js\">"), "{page}");
    assert!(
        page.contains("\"keywords\":[\"let\""),
        "the page carries the keywords"
    );
    let (status, js) = http(server.port, "GET", "/editor.js", "localhost", "");
    assert_eq!(status, 200);
    assert!(js.contains("BlkEditor"));
    // the script as it is: the picture of the network and blk run's count
    let text = std::fs::read_to_string(&file).expect("script");
    let (status, body) = http(server.port, "POST", "/eval", "localhost", &text);
    assert_eq!(status, 200);
    let r: serde_json::Value = serde_json::from_str(&body).expect("json");
    assert_eq!(r["ok"], true, "{r}");
    assert_eq!(r["nodes"].as_u64(), Some(want as u64));
    assert_eq!(r["shown"], "network of 30 blocks");
    assert!(r["svg"].as_str().is_some_and(|s| s.starts_with("<svg")));
    // preview mode writes nothing
    assert!(!dir.path().join("channel_loop.vtu").exists());
    assert!(!dir.path().join("case").exists());
    // an error: code, message and the span in the editor's UTF-16 units
    let bad = "# é😀\nprnt x\n";
    let (_, body) = http(server.port, "POST", "/eval", "localhost", bad);
    let r: serde_json::Value = serde_json::from_str(&body).expect("json");
    assert_eq!(r["ok"], false);
    let d = &r["diagnostics"][0];
    assert_eq!(d["code"], "blk::parse");
    assert_eq!(
        (d["from"].as_u64(), d["to"].as_u64()),
        (Some(6), Some(10)),
        "{d}"
    );
    assert!(d["message"]
        .as_str()
        .is_some_and(|m| m.contains("did you mean `print`?")));
    // another host name is refused (DNS rebinding), and so is a non-loopback bind
    let (status, _) = http(server.port, "GET", "/", "evil.example", "");
    assert_eq!(status, 403);
    let o = common::blk()
        .args(["serve", "--bind", "0.0.0.0"])
        .arg(&file)
        .output()
        .expect("blk serve");
    assert_eq!(common::code(&o), 2);
    assert!(
        common::stderr(&o).contains("loopback only"),
        "{}",
        common::stderr(&o)
    );
    // saving from the page writes the file
    let edited = text.replace("param n = 16", "param n = 24");
    let (status, _) = http(server.port, "POST", "/save", "localhost", &edited);
    assert_eq!(status, 200);
    assert_eq!(std::fs::read_to_string(&file).expect("saved"), edited);
}

#[test]
fn the_page_redraws_in_a_real_browser() {
    if std::env::var("BLK_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_BROWSER=1: SKIPPING the browser test of blk serve !!!");
        return;
    }
    let dir = common::scratch("serve-browser");
    let file = channel_copy(dir.path());
    let want = nodes_by_blk_run(&file, &[]);
    let coarse = nodes_by_blk_run(&file, &["n=8"]);
    // a 3D block with named faces, for the WebGL view
    let solid = dir.path().join("solid.blk");
    let solid_src = "block H = box((0, 0, 0), (2, 1, 1))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 4)\nface H[0] named \"inlet\" type patch\nface H[1] named \"outlet\" type patch\nface H[5] named \"lid\" type wall\n";
    std::fs::write(&solid, format!("{solid_src}write H \"h.vtu\"\n")).expect("solid");
    let solid_nodes = {
        let out = common::scratch("serve-solid");
        wrote_nodes(&common::run_file(&solid, out.path()), "h.vtu")
    };
    std::fs::write(&solid, solid_src).expect("solid");
    let server = serve(&file);
    let artefacts = Path::new(ROOT).join("target/web-artefacts");
    std::fs::create_dir_all(&artefacts).expect("artefacts");
    let o = Command::new("node")
        .arg(Path::new(ROOT).join("tests/web/page.mjs"))
        .arg(format!("http://127.0.0.1:{}/", server.port))
        .arg(&file)
        .arg(&artefacts)
        .arg(&solid)
        .output()
        .expect("node (installed by scripts/ci/install-deps.sh)");
    let out = common::stdout(&o);
    assert!(
        o.status.success(),
        "the page test failed:\n{}\n{out}",
        common::stderr(&o)
    );
    let seen: serde_json::Value =
        serde_json::from_str(out.lines().last().expect("json line")).expect("json");
    // the first picture shows what blk run makes
    assert_eq!(seen["first"]["nodes"].as_u64(), Some(want as u64), "{seen}");
    assert!(seen["first"]["svg"].as_u64() > Some(10_000), "{seen}");
    assert!(
        seen["first"]["highlighted"].as_u64() > Some(50),
        "no highlighting: {seen}"
    );
    // an edit in the page: the new block (3 × 3 elements, 16 nodes) drawn
    assert_eq!(seen["edited"]["nodes"], 16, "{seen}");
    assert_eq!(seen["edited"]["shown"], "block Extra", "{seen}");
    // a keystroke to a redrawn picture is measured (a benchmark, not a
    // timed test: bench/serve.sh gives the numbers of the release build)
    let r = &seen["redraw_ms"];
    eprintln!("keystroke to redrawn picture: {r}");
    assert!(r["median"].as_f64() > Some(0.0), "{r}");
    // a typo: squiggle on it, message with the code and the fix, stale picture
    assert_eq!(seen["error"]["squiggle"], "prnt", "{seen}");
    assert_eq!(seen["error"]["stale"], true, "{seen}");
    let tip = seen["error"]["tooltip"].as_str().unwrap_or("");
    assert!(
        tip.contains("blk::parse") && tip.contains("did you mean `print`?"),
        "{tip}"
    );
    // a save by another editor: redrawn with the new number
    assert_eq!(
        seen["saved"]["nodes"].as_u64(),
        Some(coarse as u64),
        "{seen}"
    );
    // labels stay readable when zoomed, and switch off
    let (a, b) = (
        seen["zoom"]["before"].as_f64().unwrap_or(0.0),
        seen["zoom"]["after"].as_f64().unwrap_or(0.0),
    );
    assert!(
        a > 0.0 && (b - a).abs() < 0.25 * a,
        "label height {a} → {b}"
    );
    assert_eq!(seen["labels_hidden"], true);
    // each element names its sub-block and quality on hover; all coloured
    let hover = seen["hover"].as_str().unwrap_or("");
    assert!(
        hover.starts_with("element ")
            && hover.contains("of sub-block")
            && hover.contains("scaled Jacobian"),
        "{hover}"
    );
    assert!(seen["elements"].as_u64() > Some(100), "{seen}");
    assert_eq!(seen["coloured"], seen["elements"], "{seen}");
    // the variant table of N = [12, 6, 7, 11]: 120 rows (docs/design.md §3.3)
    let v = &seen["variants"];
    assert_eq!(v["rows"], 120, "{v}");
    assert!(
        v["head"]
            .as_str()
            .is_some_and(|h| h.contains("120 variants")),
        "{v}"
    );
    let sorted: Vec<u64> = v["sorted"]
        .as_array()
        .map(|a| a.iter().filter_map(|x| x.as_u64()).collect())
        .unwrap_or_default();
    assert_eq!(sorted.len(), 120);
    assert!(
        sorted.windows(2).all(|w| w[0] <= w[1]),
        "not sorted by elements: {sorted:?}"
    );
    // the paper's Fig. 8 row, drawn: 77 elements, 96 nodes
    assert_eq!(
        v["picked"]["line"], "refine B with pair(n = [4, 3, 1, 4, 3, 3], corner = 0)",
        "{v}"
    );
    assert_eq!(
        (v["picked"]["cells"].as_u64(), v["picked"]["nodes"].as_u64()),
        (Some(77), Some(96)),
        "{v}"
    );
    assert_eq!(v["inserted"], "ok", "{v}");
    // the 3D view: blk run's node count, the named patches and the default one
    let s = &seen["solid"];
    assert_eq!(s["nodes"].as_u64(), Some(solid_nodes), "{s}");
    let patches: Vec<&str> = s["patches"]
        .as_array()
        .map(|a| a.iter().filter_map(|p| p.as_str()).collect())
        .unwrap_or_default();
    for p in ["inlet", "outlet", "lid"] {
        assert!(patches.contains(&p), "{patches:?}");
    }
    assert!(
        patches.len() >= 4,
        "the unnamed faces' default patch too: {patches:?}"
    );
    assert_eq!(s["turned"], true, "dragging did not turn the view: {s}");
    assert_eq!(
        s["clipped"], true,
        "the clipping plane changed nothing: {s}"
    );
    assert_eq!(seen["page_errors"], serde_json::json!([]), "{seen}");
}

/// The bundles in the binary are what `npm run build` makes of
/// web/src/editor.js and viewer.js with the locked packages (esbuild is
/// deterministic).
#[test]
fn the_embedded_bundles_are_built_from_their_sources() {
    if std::env::var("BLK_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_BROWSER=1: SKIPPING the editor bundle check !!!");
        return;
    }
    let web = Path::new(ROOT).join("web");
    let out = common::scratch("serve-bundle");
    for (source, global, kept) in [
        ("src/editor.js", "BlkEditor", "dist/editor.js"),
        ("src/viewer.js", "BlkViewer", "dist/viewer.js"),
    ] {
        let bundle = out.path().join(global);
        let o = Command::new(web.join("node_modules/.bin/esbuild"))
            .current_dir(&web)
            .args([
                source,
                "--bundle",
                "--minify",
                "--format=iife",
                &format!("--global-name={global}"),
                "--legal-comments=eof",
            ])
            .arg(format!("--outfile={}", bundle.display()))
            .output()
            .expect("esbuild (npm ci in web/, by scripts/ci/install-deps.sh)");
        assert!(o.status.success(), "{}", common::stderr(&o));
        let made = std::fs::read(&bundle).expect("bundle");
        let old = std::fs::read(web.join(kept)).expect("kept bundle");
        assert!(
            made == old,
            "web/{kept} is out of date: run `npm run build` in web/"
        );
    }
}

/// The first server-sent event (its `data:` JSON), waiting at most 20 s.
fn next_event(port: u16, trigger: impl FnOnce()) -> serde_json::Value {
    let mut s = TcpStream::connect(("127.0.0.1", port)).expect("connect");
    write!(s, "GET /events HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n").expect("request");
    s.set_read_timeout(Some(std::time::Duration::from_secs(20)))
        .expect("timeout");
    let mut r = BufReader::new(s);
    let mut line = String::new();
    // the connection is open once the comment arrives
    while !line.starts_with(": connected") {
        line.clear();
        assert!(r.read_line(&mut line).expect("events") > 0, "events closed");
    }
    trigger();
    loop {
        line.clear();
        assert!(r.read_line(&mut line).expect("an event within 20 s") > 0);
        if let Some(data) = line.strip_prefix("data: ") {
            return serde_json::from_str(data).expect("event json");
        }
    }
}

#[test]
fn blk_view_shows_a_mesh_file_and_redraws_when_it_is_rewritten() {
    let dir = common::scratch("view-http");
    let file = channel_copy(dir.path());
    std::fs::write(
        &file,
        std::fs::read_to_string(&file)
            .unwrap()
            .replace(".vtu\"", ".msh\""),
    )
    .unwrap();
    let run = |set: &[&str]| -> u64 {
        let mut c = common::blk();
        c.arg("run").arg(&file).arg("--out").arg(dir.path());
        for s in set {
            c.args(["--set", s]);
        }
        let o = c.output().expect("blk run");
        assert!(o.status.success(), "{}", common::stderr(&o));
        wrote_nodes(&common::stdout(&o), "channel_loop.msh")
    };
    let fine = run(&[]);
    let mesh = dir.path().join("channel_loop.msh");
    let server = start("view", &mesh);
    let (status, page) = http(server.port, "GET", "/", "127.0.0.1", "");
    assert_eq!(status, 200);
    assert!(page.contains("<b>blk view</b>") && page.contains("\"view\":true"));
    let (status, body) = http(server.port, "POST", "/eval", "127.0.0.1", "");
    assert_eq!(status, 200);
    let v: serde_json::Value = serde_json::from_str(&body).expect("json");
    assert_eq!(v["ok"], true, "{v}");
    assert_eq!(v["nodes"].as_u64(), Some(fine));
    assert_eq!(v["cell_kind"], "quads");
    let shown = v["shown"].as_str().unwrap();
    assert!(
        shown.contains("blocks found") && shown.contains("singular vertices"),
        "{shown}"
    );
    let svg = v["svg"].as_str().unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("<g id=\"mesh\""),
        "the mesh drawn"
    );
    // the elements for hover and colouring: 4 corners, 3 qualities and a
    // sub-block each, inside the picture
    let e = &v["elements"];
    let cells = v["cells"].as_u64().unwrap() as usize;
    assert_eq!(e["corners"].as_array().unwrap().len(), 8 * cells);
    assert_eq!(e["quality"].as_array().unwrap().len(), 3 * cells);
    assert_eq!(e["sub_block"].as_array().unwrap().len(), cells);
    let blocks = e["sub_blocks"].as_array().unwrap().len();
    assert!(e["sub_block"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| (s.as_u64().unwrap() as usize) < blocks));
    for q in e["quality"].as_array().unwrap().chunks(3) {
        let (sj, lo, hi) = (
            q[0].as_f64().unwrap(),
            q[1].as_f64().unwrap(),
            q[2].as_f64().unwrap(),
        );
        assert!(
            (0.0..=1.0).contains(&sj) && 0.0 < lo && lo <= hi && hi < 180.0,
            "{q:?}"
        );
    }
    // the page changes no file
    let (status, _) = http(server.port, "POST", "/save", "127.0.0.1", "x");
    assert_eq!(status, 403);
    // blk run writes the file again (atomically, by renaming): redrawn
    let mut coarse = 0;
    let event = next_event(server.port, || coarse = run(&["n=8"]));
    assert_ne!(coarse, fine);
    assert_eq!(event["result"]["nodes"].as_u64(), Some(coarse), "{event}");
    // a broken file: an error, the page keeps its picture
    let event = next_event(server.port, || {
        std::fs::write(&mesh, "$MeshFormat\n9.9 0 8\n").unwrap()
    });
    assert_eq!(event["result"]["ok"], false);
    let message = event["result"]["diagnostics"][0]["message"]
        .as_str()
        .unwrap();
    assert!(
        message.contains("blk::mesh-file") && message.contains("9.9"),
        "{message}"
    );
    // a hex mesh: the boundary for the 3D view
    let hex = dir.path().join("h.vtu");
    let script = dir.path().join("h.blk");
    std::fs::write(&script, "block H = box((0, 0, 0), (2, 1, 1))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3])\nwrite H \"h.vtu\"\n").unwrap();
    let nodes = wrote_nodes(&common::run_file(&script, dir.path()), "h.vtu");
    let server = start("view", &hex);
    let (_, body) = http(server.port, "POST", "/eval", "127.0.0.1", "");
    let v: serde_json::Value = serde_json::from_str(&body).expect("json");
    assert_eq!(v["nodes"].as_u64(), Some(nodes));
    assert_eq!(v["cell_kind"], "hexes");
    let solid = &v["solid"];
    // points and quads as base64 of little-endian f32 / u16 (fewer than
    // 65,536 points)
    let decode = |s: &serde_json::Value| blkmesh::read::vtu::base64(s.as_str().unwrap()).unwrap();
    let points = solid["points"].as_u64().unwrap() as usize;
    assert_eq!(solid["index"], "u16");
    let xyz: Vec<f32> = decode(&solid["positions"])
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    assert_eq!(xyz.len(), 3 * points);
    // the box (0, 0, 0)–(2, 1, 1): its boundary points on its faces
    assert!(xyz.chunks(3).all(|p| (0.0..=2.0).contains(&p[0])
        && (0.0..=1.0).contains(&p[1])
        && (0.0..=1.0).contains(&p[2])));
    let u16s = |b: &[u8]| -> Vec<u32> {
        b.chunks_exact(2)
            .map(|b| u32::from(u16::from_le_bytes([b[0], b[1]])))
            .collect()
    };
    let mut faces = 0;
    let mut all_quads = Vec::new();
    for p in solid["patches"].as_array().unwrap() {
        let quads = u16s(&decode(&p["quads"]));
        assert_eq!(quads.len(), 4 * p["faces"].as_u64().unwrap() as usize);
        assert!(quads.iter().all(|&q| (q as usize) < points));
        faces += quads.len() / 4;
        all_quads.push(quads);
    }
    assert!(faces > 0);
    assert!(
        !solid["singular"].as_array().unwrap().is_empty(),
        "pair3d has singular edges"
    );
    // the page's form: the JSON's length, the JSON, the arrays raw at
    // offsets a multiple of 4 from their start; the same values
    let (status, frame) = http_bytes(
        server.port,
        "POST",
        "/eval",
        "127.0.0.1",
        "Accept: application/x-blk-result\r\n",
        "",
    );
    assert_eq!(status, 200);
    let n = u32::from_le_bytes(frame[..4].try_into().unwrap()) as usize;
    let head: serde_json::Value = serde_json::from_slice(&frame[4..4 + n]).expect("json");
    let arrays = &frame[(4 + n).next_multiple_of(4)..];
    let slice = |a: &serde_json::Value| {
        let at = a["at"].as_u64().unwrap() as usize;
        assert_eq!(at % 4, 0, "{a}");
        &arrays[at..at + a["bytes"].as_u64().unwrap() as usize]
    };
    assert_eq!(head["nodes"], v["nodes"]);
    assert_eq!(
        slice(&head["solid"]["positions"]),
        decode(&solid["positions"])
    );
    let framed: Vec<Vec<u32>> = head["solid"]["patches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| u16s(slice(&p["quads"])))
        .collect();
    assert_eq!(framed, all_quads);
    assert_eq!(head["solid"]["singular"], solid["singular"]);
    // a file blk view cannot show is said at once
    let text = dir.path().join("notes.txt");
    std::fs::write(&text, "hello").unwrap();
    let o = common::blk()
        .args(["view", "--port", "0"])
        .arg(&text)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        common::stderr(&o).contains(".vtu, .vtk and .msh"),
        "{}",
        common::stderr(&o)
    );
}

#[test]
fn blk_view_in_a_real_browser() {
    if std::env::var("BLK_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_BROWSER=1: SKIPPING the browser test of blk view !!!");
        return;
    }
    let dir = common::scratch("view-browser");
    let script = dir.path().join("m.blk");
    std::fs::write(
        &script,
        "block B = quad((0, 0), (2, 0), (2, 1.5), (0, 1)) divisions [12, 7, 9, 10]\nrefine B with pair(choose = max_min_angle)\nwrite B \"b.msh\"\nblock H = box((0, 0, 0), (2, 1, 1))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3])\nface H[0] named \"inlet\" type patch\nwrite H \"h.msh\"\n",
    )
    .unwrap();
    let out = common::run_file(&script, dir.path());
    let (flat_nodes, hex_nodes) = (wrote_nodes(&out, "b.msh"), wrote_nodes(&out, "h.msh"));
    let flat = start("view", &dir.path().join("b.msh"));
    let solid = start("view", &dir.path().join("h.msh"));
    let artefacts = Path::new(ROOT).join("target/web-artefacts");
    std::fs::create_dir_all(&artefacts).expect("artefacts");
    let o = Command::new("node")
        .arg(Path::new(ROOT).join("tests/web/view.mjs"))
        .arg(format!("http://127.0.0.1:{}/", flat.port))
        .arg(format!("http://127.0.0.1:{}/", solid.port))
        .arg(&artefacts)
        .output()
        .expect("node (installed by scripts/ci/install-deps.sh)");
    let out = common::stdout(&o);
    assert!(
        o.status.success(),
        "the view test failed:\n{}\n{out}",
        common::stderr(&o)
    );
    let seen: serde_json::Value =
        serde_json::from_str(out.lines().last().expect("json line")).expect("json");
    let f = &seen["flat"];
    assert_eq!(f["nodes"].as_u64(), Some(flat_nodes), "{seen}");
    assert_eq!(f["editor_hidden"], true, "{seen}");
    assert!(
        f["title"].as_str().unwrap().starts_with("blk view"),
        "{seen}"
    );
    assert!(
        f["shown"].as_str().unwrap().contains("2 singular vertices"),
        "{seen}"
    );
    assert!(f["vertices"].as_u64() >= Some(2), "{seen}");
    assert!(
        f["picture_width"].as_f64() > Some(900.0),
        "the picture takes the page: {seen}"
    );
    assert!(
        f["hover"].as_str().unwrap().contains("scaled Jacobian"),
        "{seen}"
    );
    assert_eq!(f["coloured"], f["cells"], "{seen}");
    let s = &seen["solid"];
    assert_eq!(s["nodes"].as_u64(), Some(hex_nodes), "{seen}");
    let patches: Vec<&str> = s["patches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    assert!(patches.contains(&"inlet"), "{seen}");
    assert!(s["drawn"].as_u64() > Some(10_000), "{seen}");
}
