//! `blk serve FILE`: a local page that redraws the mesh as the script is
//! edited, in the page or by another editor (docs/serve.md). Loopback
//! only; everything the page needs is in the binary (`web/`: the page,
//! and the CodeMirror bundle built from the npm registry by `npm run
//! build`).
//!
//! Routes: `GET /` (the page), `/editor.js`, `/app.js`, `/app.css`;
//! `GET /source` (the file); `POST /eval` (a text → the picture and the
//! diagnostics as JSON); `POST /save` (the editor's text into the file);
//! `GET /events` (server-sent events: the file changed on disk, with its
//! new text and result).

use crate::diag::{Diagnostic, Severity};
use crate::eval::{Options, Session};
use serde_json::{json, Value as Json};
use std::io::Read;
use std::net::IpAddr;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const PAGE: &str = include_str!("../../web/page/index.html");
const APP_JS: &str = include_str!("../../web/page/app.js");
const APP_CSS: &str = include_str!("../../web/page/app.css");
const EDITOR_JS: &str = include_str!("../../web/dist/editor.js");
const VIEWER_JS: &str = include_str!("../../web/dist/viewer.js");

/// Where and what to serve.
pub struct ServeOptions {
    pub file: PathBuf,
    pub bind: IpAddr,
    /// 0: any free port (the address is printed).
    pub port: u16,
    /// `blk view`: the file is a mesh to show, not a script to edit.
    pub view: bool,
}

/// Why the server could not start.
#[derive(Debug)]
pub enum ServeError {
    /// Not a loopback address: the page edits files, so it is never offered
    /// to another machine.
    NotLoopback(IpAddr),
    Bind(String),
    File(String),
}

impl std::fmt::Display for ServeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ServeError::NotLoopback(a) => write!(
                f,
                "blk serve listens on loopback only (127.0.0.1 or ::1), not {a}: the page can change files"
            ),
            ServeError::Bind(e) => write!(f, "cannot listen: {e}"),
            ServeError::File(e) => write!(f, "{e}"),
        }
    }
}

/// The clients waiting for events.
type Clients = Arc<Mutex<Vec<mpsc::Sender<String>>>>;

/// Serves until the process ends. `ready` gets the bound address once the
/// server listens (the CLI prints it).
pub fn run(opts: ServeOptions, ready: impl FnOnce(std::net::SocketAddr)) -> Result<(), ServeError> {
    if !opts.bind.is_loopback() {
        return Err(ServeError::NotLoopback(opts.bind));
    }
    let file = std::fs::canonicalize(&opts.file)
        .map_err(|e| ServeError::File(format!("cannot read {}: {e}", opts.file.display())))?;
    let mode = if opts.view { Mode::View } else { Mode::Script };
    if mode == Mode::View {
        // a file that cannot be shown is said at once (later changes are
        // shown on the page)
        crate::read::read_mesh(&file).map_err(|e| ServeError::File(e.to_string()))?;
    } else {
        crate::syntax::read_source(&file)
            .map_err(|e| ServeError::File(format!("cannot read {}: {e}", file.display())))?;
    }
    let server = tiny_http::Server::http((opts.bind, opts.port))
        .map_err(|e| ServeError::Bind(e.to_string()))?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| ServeError::Bind("not an IP address".into()))?;
    let clients: Clients = Arc::default();
    let shown_name = opts.file.display().to_string();
    let _watcher = watch(&file, &shown_name, mode, clients.clone());
    ready(addr);
    for request in server.incoming_requests() {
        let (file, clients, name) = (file.clone(), clients.clone(), shown_name.clone());
        let port = addr.port();
        std::thread::spawn(move || handle(request, &file, &name, mode, &clients, port));
    }
    Ok(())
}

/// What is served: a script to edit (`blk serve`) or a mesh file to show
/// (`blk view`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Script,
    View,
}

/// Watches the file's folder (editors save by renaming, and so does blk
/// when it writes a mesh) and sends every change of the file, evaluated,
/// to the clients.
fn watch(
    file: &Path,
    name: &str,
    mode: Mode,
    clients: Clients,
) -> Option<notify::RecommendedWatcher> {
    use notify::Watcher;
    let (tx, rx) = mpsc::channel::<()>();
    let target = file.to_path_buf();
    let mut watcher = notify::recommended_watcher(move |ev: notify::Result<notify::Event>| {
        if let Ok(ev) = ev {
            if ev.paths.iter().any(|p| p.file_name() == target.file_name()) {
                let _ = tx.send(());
            }
        }
    })
    .ok()?;
    watcher
        .watch(file.parent()?, notify::RecursiveMode::NonRecursive)
        .ok()?;
    let file = file.to_path_buf();
    let name = name.to_string();
    std::thread::spawn(move || {
        // what the file was: its text (a script) or its bytes (a mesh)
        let state = |file: &Path| std::fs::read(file).ok();
        let mut last = state(&file);
        while rx.recv().is_ok() {
            // one save is several events: let them settle
            std::thread::sleep(Duration::from_millis(60));
            while rx.try_recv().is_ok() {}
            let now = state(&file);
            if now.is_none() || now == last {
                continue;
            }
            last = now;
            let event = match mode {
                Mode::Script => {
                    let Ok(text) = crate::syntax::read_source(&file) else {
                        continue;
                    };
                    let result = evaluate(&text, &file, &name, &mut Arrays::Base64);
                    json!({"kind": "file", "text": text, "result": result})
                }
                Mode::View => json!({
                    "kind": "file",
                    "text": "",
                    "result": view(&file, &name, &mut Arrays::Base64)
                }),
            }
            .to_string();
            clients
                .lock()
                .map(|mut c| c.retain(|tx| tx.send(event.clone()).is_ok()))
                .ok();
        }
    });
    Some(watcher)
}

fn reply(request: tiny_http::Request, status: u16, kind: &str, body: String) {
    reply_bytes(request, status, kind, body.into_bytes());
}

fn reply_bytes(request: tiny_http::Request, status: u16, kind: &str, body: Vec<u8>) {
    // the whole response in one write: headers and body written apart
    // wait for the browser's delayed acknowledgement of the first part
    // (Nagle's algorithm), 40 ms on every small answer
    let reason = match status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        _ => "Internal Server Error",
    };
    let mut bytes = format!(
        "HTTP/1.1 {status} {reason}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n",
        body.len()
    )
    .into_bytes();
    bytes.extend_from_slice(&body);
    let mut w = request.into_writer();
    let _ = w.write_all(&bytes).and_then(|()| w.flush());
}

/// Where a 3D boundary's arrays go in a result: inline as base64 (the
/// server-sent events are text), or raw after the result's JSON when the
/// page asks for that (`Accept: application/x-blk-result`): a third fewer
/// bytes to receive and nothing to decode.
pub enum Arrays {
    Base64,
    Appended(Vec<u8>),
}

/// The binary form of a result: the JSON's length (u32, little-endian),
/// the JSON, zeros to a multiple of 4 bytes, then the arrays, each at a
/// multiple of 4 bytes from there (`{"at": offset, "bytes": length}` in
/// the JSON), so that the page views them in place.
const RESULT_FRAME: &str = "application/x-blk-result";

impl Arrays {
    fn asked(request: &tiny_http::Request) -> Arrays {
        let binary = request
            .headers()
            .iter()
            .any(|h| h.field.equiv("Accept") && h.value.as_str().contains(RESULT_FRAME));
        if binary {
            Arrays::Appended(Vec::new())
        } else {
            Arrays::Base64
        }
    }

    /// One array's bytes, as its JSON stands for them.
    fn put(&mut self, bytes: &[u8]) -> Json {
        match self {
            Arrays::Base64 => json!(base64(bytes)),
            Arrays::Appended(all) => {
                let at = all.len();
                all.extend_from_slice(bytes);
                all.resize(all.len().next_multiple_of(4), 0);
                json!({"at": at, "bytes": bytes.len()})
            }
        }
    }
}

/// A result as JSON, or in the binary frame when its arrays were kept
/// apart.
fn reply_result(request: tiny_http::Request, result: &Json, arrays: Arrays) {
    let text = result.to_string();
    let Arrays::Appended(tail) = arrays else {
        return reply(request, 200, "application/json", text);
    };
    let Ok(n) = u32::try_from(text.len()) else {
        return reply(request, 500, "text/plain", "result too large\n".into());
    };
    let mut body = Vec::with_capacity(8 + text.len() + tail.len());
    body.extend_from_slice(&n.to_le_bytes());
    body.extend_from_slice(text.as_bytes());
    body.resize(body.len().next_multiple_of(4), 0);
    body.extend_from_slice(&tail);
    reply_bytes(request, 200, RESULT_FRAME, body);
}

/// A Host header other than this machine's loopback names is refused: a
/// page elsewhere cannot reach the server by renaming itself (DNS
/// rebinding).
fn host_ok(request: &tiny_http::Request, port: u16) -> bool {
    request
        .headers()
        .iter()
        .find(|h| h.field.equiv("Host"))
        .is_none_or(|h| {
            let host = h.value.as_str();
            ["127.0.0.1", "localhost", "[::1]"]
                .iter()
                .any(|name| host == *name || host == format!("{name}:{port}"))
        })
}

fn handle(
    mut request: tiny_http::Request,
    file: &Path,
    name: &str,
    mode: Mode,
    clients: &Clients,
    port: u16,
) {
    use tiny_http::Method;
    if !host_ok(&request, port) {
        return reply(
            request,
            403,
            "text/plain",
            "blk serve answers on localhost only\n".into(),
        );
    }
    let url = request.url().split('?').next().unwrap_or("").to_string();
    match (request.method(), url.as_str()) {
        (Method::Get, "/") => reply(request, 200, "text/html; charset=utf-8", page(name, mode)),
        (Method::Get, "/source") if mode == Mode::View => reply(
            request,
            200,
            "application/json",
            json!({"file": name, "text": ""}).to_string(),
        ),
        (Method::Post, "/eval") if mode == Mode::View => {
            let mut arrays = Arrays::asked(&request);
            let result = view(file, name, &mut arrays);
            reply_result(request, &result, arrays);
        }
        (Method::Post, "/save") if mode == Mode::View => reply(
            request,
            403,
            "text/plain",
            "blk view does not change the mesh file\n".into(),
        ),
        (Method::Get, "/editor.js") => reply(request, 200, "text/javascript", EDITOR_JS.into()),
        (Method::Get, "/viewer.js") => reply(request, 200, "text/javascript", VIEWER_JS.into()),
        (Method::Get, "/app.js") => reply(request, 200, "text/javascript", APP_JS.into()),
        (Method::Get, "/app.css") => reply(request, 200, "text/css", APP_CSS.into()),
        (Method::Get, "/source") => match crate::syntax::read_source(file) {
            Ok(text) => reply(
                request,
                200,
                "application/json",
                json!({"file": name, "text": text}).to_string(),
            ),
            Err(e) => reply(
                request,
                500,
                "text/plain",
                format!("cannot read {name}: {e}\n"),
            ),
        },
        (Method::Post, "/eval") => match body(&mut request) {
            Ok(text) => {
                let mut arrays = Arrays::asked(&request);
                let result = evaluate(&text, file, name, &mut arrays);
                reply_result(request, &result, arrays);
            }
            Err(e) => reply(request, 400, "text/plain", e),
        },
        (Method::Post, "/save") => match body(&mut request) {
            Ok(text) => match crate::write::atomic_write(file, |w| w.write_all(text.as_bytes())) {
                Ok(()) => reply(
                    request,
                    200,
                    "application/json",
                    json!({"saved": name}).to_string(),
                ),
                Err(e) => reply(
                    request,
                    500,
                    "text/plain",
                    format!("cannot save {name}: {e}\n"),
                ),
            },
            Err(e) => reply(request, 400, "text/plain", e),
        },
        (Method::Get, "/events") => {
            let (tx, rx) = mpsc::channel();
            if let Ok(mut c) = clients.lock() {
                c.push(tx);
            }
            // the response by hand: each event is written and flushed at
            // once (a chunked body would wait for 8 KiB)
            let mut w = request.into_writer();
            let _ = stream_events(&mut *w, &rx);
        }
        _ => reply(request, 404, "text/plain", format!("no page {url}\n")),
    }
}

/// A request body as text, at most the size of a script.
fn body(request: &mut tiny_http::Request) -> Result<String, String> {
    let limit = crate::syntax::max_source_bytes();
    let mut text = String::new();
    request
        .as_reader()
        .take(limit + 1)
        .read_to_string(&mut text)
        .map_err(|e| format!("the body is not text: {e}\n"))?;
    if text.len() as u64 > limit {
        return Err("the script is larger than a script may be\n".into());
    }
    Ok(text)
}

/// The events of one client as `text/event-stream`: each message a
/// `data:` line, a comment every 15 s to keep the connection open; until
/// the client goes away (a write fails) or the server stops.
fn stream_events(w: &mut dyn std::io::Write, rx: &mpsc::Receiver<String>) -> std::io::Result<()> {
    w.write_all(
        b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n: connected\n\n",
    )?;
    w.flush()?;
    loop {
        let chunk = match rx.recv_timeout(Duration::from_secs(15)) {
            Ok(msg) => format!("data: {msg}\n\n"),
            Err(mpsc::RecvTimeoutError::Timeout) => ": ping\n\n".to_string(),
            Err(mpsc::RecvTimeoutError::Disconnected) => return Ok(()),
        };
        w.write_all(chunk.as_bytes())?;
        w.flush()?;
    }
}

/// The page, with the language's words for the editor's highlighting.
fn page(name: &str, mode: Mode) -> String {
    let names = json!({
        "file": name,
        "view": mode == Mode::View,
        "keywords": crate::names::KEYWORDS.iter().map(|k| k.word).collect::<Vec<_>>(),
        "builtins": crate::eval::BUILTINS.iter().map(|b| b.name).collect::<Vec<_>>(),
    });
    // `</` cannot end the script element early
    let names = names.to_string().replace("</", "<\\/");
    let title = match mode {
        Mode::Script => "blk serve",
        Mode::View => "blk view",
    };
    PAGE.replace("{{NAMES}}", &names)
        .replace("{{TITLE}}", title)
        .replace("{{FILE}}", &html_escape(name))
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Runs a text as the file would run (its folder for relative paths and
/// modules) in preview mode: every mesh built, no file written. The
/// picture, what it shows, the counts, what `print` printed and the
/// diagnostics (offsets in UTF-16 units, as the editor counts).
pub fn evaluate(text: &str, file: &Path, name: &str, arrays: &mut Arrays) -> Json {
    let dir = file
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let mut session = Session::new(Options {
        out_dir: std::env::temp_dir(),
        source_dir: dir.clone(),
        project_dir: dir,
        script_file: Some(file.to_path_buf()),
        preview: true,
        ..Options::default()
    });
    let t0 = Instant::now();
    let diags = session.run_named(name, text);
    let printed = session.take_output();
    let failed = diags.iter().any(|d| d.severity == Severity::Error);
    let preview = if failed {
        crate::eval::Preview::default()
    } else {
        session.preview()
    };
    let families: Vec<Json> = session.families().iter().map(|f| family_json(f)).collect();
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    let mut out = preview_json(&preview, arrays);
    out["variants"] = json!(families);
    out["ok"] = json!(!failed);
    out["printed"] = json!(printed);
    out["diagnostics"] = json!(diags
        .iter()
        .map(|d| diagnostic_json(d, text))
        .collect::<Vec<_>>());
    out["rendered"] = json!(crate::diag::render_sources(&diags, &session.sources, false));
    out["ms"] = json!((ms * 10.0).round() / 10.0);
    out
}

/// What a picture is, for the page (a script's run and a viewed file
/// alike): what it shows, the SVG or the 3D boundary, counts, elements.
fn preview_json(p: &crate::eval::Preview, arrays: &mut Arrays) -> Json {
    json!({
        "shown": p.shown,
        "svg": p.svg,
        "nodes": p.nodes,
        "cells": p.cells,
        "cell_kind": p.cell_kind,
        "elements": p.elements.as_ref().map(cells_json),
        "solid": p.solid.as_ref().map(|b| solid_json(b, arrays)),
    })
}

/// The code of a mesh file `blk view` cannot show (the page's one
/// diagnostic; scripts never give it).
pub const MESH_FILE: &str = "blk::mesh-file";

/// A mesh file for the page, in [`evaluate`]'s form: a 2D mesh drawn as
/// `write … ".svg"` draws a script's (its blocks found from the quads), a
/// hex mesh's boundary for the 3D view; a file that cannot be read is one
/// error diagnostic (the page keeps the last picture, marked stale).
pub fn view(file: &Path, name: &str, arrays: &mut Arrays) -> Json {
    let t0 = Instant::now();
    let shown = crate::read::read_mesh(file).and_then(|mesh| view_of(&mesh, name));
    let ms = (t0.elapsed().as_secs_f64() * 1e4).round() / 10.0;
    let mut out = match shown {
        Ok(p) => {
            let mut out = preview_json(&p, arrays);
            out["ok"] = json!(true);
            out["diagnostics"] = json!([]);
            out["rendered"] = json!("");
            out
        }
        Err(e) => json!({
            "ok": false,
            "shown": "",
            "diagnostics": [{"from": 0, "to": 0, "severity": "error", "code": MESH_FILE, "message": format!("{}: {e}", MESH_FILE)}],
            "rendered": format!("{name}: {e}\n"),
        }),
    };
    out["variants"] = json!([]);
    out["printed"] = json!("");
    out["ms"] = json!(ms);
    out
}

/// The picture of a mesh read from a file.
fn view_of(
    mesh: &crate::read::FileMesh,
    name: &str,
) -> Result<crate::eval::Preview, crate::read::ReadError> {
    if mesh.dimension() == 3 {
        let solid = crate::read::structure::boundary_3d(mesh)?;
        return Ok(crate::eval::Preview {
            shown: format!("{name} (hexes)"),
            svg: None,
            nodes: mesh.points.len(),
            cells: mesh.hexes.len(),
            cell_kind: "hexes",
            solid: Some(solid),
            elements: None,
        });
    }
    let blocks = crate::read::structure::blocks_2d(mesh)?;
    let names = crate::boundary::BoundaryNames::default();
    let view = crate::write::MeshView::quads(
        name,
        &blocks.mesh,
        &blocks.blocking,
        &blocks.positions,
        &names,
    );
    let mut bytes = Vec::new();
    crate::write::svg::write_svg(&mut bytes, &view, false)
        .map_err(|e| crate::read::ReadError(format!("cannot draw: {e}")))?;
    let singular = blocks.blocking.singular_vertices().len();
    Ok(crate::eval::Preview {
        shown: format!(
            "{name}: {} found, {} (in {}{})",
            crate::fmt::count(blocks.mesh.grids.len(), "block", "blocks"),
            crate::fmt::count(singular, "singular vertex", "singular vertices"),
            blocks.axes,
            if blocks.turned {
                "; clockwise quads turned"
            } else {
                ""
            }
        ),
        svg: Some(String::from_utf8_lossy(&bytes).into_owned()),
        nodes: blocks.mesh.nodes.len(),
        cells: blocks.mesh.cells.len(),
        cell_kind: "quads",
        solid: None,
        elements: crate::write::svg::picture_cells(&view),
    })
}

/// A hex mesh's boundary for the 3D view: the points (little-endian f32)
/// and each patch's quads (little-endian point indices: u16 when there are
/// fewer than 65,536 points, else u32) as arrays, so that the page views
/// or decodes them instead of parsing 10⁵ JSON numbers; the edge runs as
/// lists.
fn solid_json(b: &crate::eval::Boundary3d, arrays: &mut Arrays) -> Json {
    let f32s: Vec<u8> = b.positions.iter().flat_map(|x| x.to_le_bytes()).collect();
    let narrow = b.positions.len() / 3 <= usize::from(u16::MAX);
    let indices = |quads: &[u32]| -> Vec<u8> {
        if narrow {
            // every index is below the point count, so it fits
            quads
                .iter()
                .flat_map(|&x| (x as u16).to_le_bytes())
                .collect()
        } else {
            quads.iter().flat_map(|x| x.to_le_bytes()).collect()
        }
    };
    json!({
        "positions": arrays.put(&f32s),
        "points": b.positions.len() / 3,
        "index": if narrow { "u16" } else { "u32" },
        "patches": b.patches.iter().map(|(name, kind, quads)| {
            json!({"name": name, "kind": kind, "faces": quads.len() / 4, "quads": arrays.put(&indices(quads))})
        }).collect::<Vec<_>>(),
        "edges": b.edges,
        "singular": b.singular,
    })
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let v = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ABC[((v >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A picture's elements for the page: corners (8 numbers each, the SVG's
/// pixels to 0.01), quality (scaled Jacobian to 0.001, angles to 0.1°) and
/// sub-block, as flat arrays.
fn cells_json(c: &crate::write::svg::PictureCells) -> Json {
    let round = |x: f32, k: f32| Json::from(((x * k).round() / k) as f64);
    json!({
        "corners": c.corners.iter().map(|&x| round(x, 100.0)).collect::<Vec<_>>(),
        "quality": c.quality.iter().flat_map(|q| [round(q[0], 1000.0), round(q[1], 10.0), round(q[2], 10.0)]).collect::<Vec<_>>(),
        "sub_block": c.sub_block,
        "sub_blocks": c.sub_blocks,
    })
}

/// The most rows of a variant table the page gets (the best first, by the
/// paper's measure, then the family's order).
pub const MAX_VARIANT_ROWS: usize = 5000;

/// A variant family for the page: what `refine` needs to take a row (the
/// block, the template, its orientation) and the rows.
fn family_json(f: &crate::build::Family) -> Json {
    let mut order: Vec<usize> = (0..f.variants.len()).collect();
    // the rows that matter most first, when there are more than are sent
    order.sort_by(|&a, &b| {
        let key = |i: usize| {
            f.variants[i]
                .min_block_angle_deg
                .unwrap_or(f64::NEG_INFINITY)
        };
        key(b).total_cmp(&key(a)).then(a.cmp(&b))
    });
    order.truncate(MAX_VARIANT_ROWS);
    order.sort_unstable();
    let rows: Vec<Json> = order
        .iter()
        .map(|&i| {
            let v = &f.variants[i];
            json!({
                "index": i + 1,
                "n": v.internal,
                "block_angle": v.min_block_angle_deg,
                "min_angle": v.min_element_angle_deg,
                "max_angle": v.max_element_angle_deg,
                "elements": v.elements,
                "size": v.size_ratio,
            })
        })
        .collect();
    json!({
        "block": f.block,
        "template": f.template,
        "orientation": f.orientation,
        "external": f.external,
        "params": f.params,
        "count": f.variants.len(),
        "best": f.best.map(|b| b + 1),
        "rows": rows,
    })
}

/// A diagnostic at its primary span in the editor's text (a span in a
/// module is shown at the start, naming the module).
fn diagnostic_json(d: &Diagnostic, text: &str) -> Json {
    let span = d.primary_span().unwrap_or_default();
    let inside = span.end <= text.len();
    let (from, to) = if inside {
        (utf16_at(text, span.start), utf16_at(text, span.end))
    } else {
        (0, 0)
    };
    let mut message = format!("{}: {}", d.code, d.message);
    if let Some(h) = &d.help {
        message.push_str(&format!("\nhelp: {h}"));
    }
    json!({
        "from": from,
        "to": to.max(from),
        "severity": match d.severity { Severity::Error => "error", Severity::Warning => "warning" },
        "code": d.code,
        "message": message,
    })
}

/// The UTF-16 offset of byte `at` of `text`.
fn utf16_at(text: &str, at: usize) -> usize {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    text[..at].encode_utf16().count()
}

#[cfg(test)]
mod tests {
    #[test]
    fn base64_as_the_standard_says() {
        assert_eq!(super::base64(b""), "");
        assert_eq!(super::base64(b"f"), "Zg==");
        assert_eq!(super::base64(b"fo"), "Zm8=");
        assert_eq!(super::base64(b"foo"), "Zm9v");
        assert_eq!(super::base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn offsets_count_utf16_units() {
        assert_eq!(super::utf16_at("ab", 1), 1);
        // `é` is two bytes and one unit, `😀` four bytes and two units
        assert_eq!(super::utf16_at("é😀x", 6), 3);
        assert_eq!(super::utf16_at("é😀x", 99), 4);
    }
}
