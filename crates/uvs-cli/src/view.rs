//! `uvs-cli view`: the built-in browser viewer, for a run's log or a live run.
//!
//! It serves one page on 127.0.0.1: `web/index.html`, `web/viewer.js` and the vendored
//! dependencies (`web/vendor/deps.js`: three.js, @mcap/core, fzstd; see `web/vendor/README.md`),
//! all embedded in the binary, so the page needs no internet. For a log the page fetches the
//! file (`/run.mcap`) and reads it with @mcap/core; for `ws://HOST:PORT` it connects to that
//! Foxglove WebSocket server (`simulate --live`, `run --live`) itself. `/source.json` tells
//! the page which.

use std::io::{Cursor, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::path::Path;
use std::sync::atomic::Ordering;
use std::time::Duration;

use anyhow::{Result, anyhow};
use serde_json::json;
use tiny_http::{Header, Response, Server};

use crate::simulate::{Outcome, interrupt_flag};

/// Arguments of `view`.
#[derive(clap::Args, Debug)]
pub struct ViewArgs {
    /// A run's MCAP log (`runs/default-1/run.mcap`), or `ws://HOST:PORT` of a live run.
    pub source: String,
    /// Port of the page on 127.0.0.1 (0: any free port, printed).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
}

const INDEX_HTML: &str = include_str!("../web/index.html");
const VIEWER_JS: &str = include_str!("../web/viewer.js");
const DEPS_JS: &[u8] = include_bytes!("../web/vendor/deps.js");
const LICENSES: &str = include_str!("../web/vendor/LICENSES.txt");

/// What the page shows.
enum Source {
    /// A log, read into memory.
    Log { name: String, bytes: Vec<u8> },
    /// A live server.
    Live { url: String },
}

/// The Foxglove WebSocket subprotocol the page and the probe speak.
pub const SUBPROTOCOL: &str = "foxglove.sdk.v1";

/// Read and check a log for the viewer: a finished MCAP file (with its summary, which the page's
/// reader needs) that has a `/scene` channel.
fn read_log(path: &Path) -> Result<Vec<u8>> {
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    let summary = mcap::Summary::read(&bytes)
        .map_err(|e| anyhow!("{shown}: not a readable MCAP log: {e}"))?
        .ok_or_else(|| {
            anyhow!("{shown}: the MCAP log has no summary section (a run that did not finish?)")
        })?;
    if !summary.channels.values().any(|c| c.topic == "/scene") {
        return Err(anyhow!(
            "{shown}: no /scene channel: not a log written by uvs-cli simulate or run"
        ));
    }
    // The chunk index must lead to readable chunks: read every message once.
    let mut n = 0usize;
    for m in mcap::MessageStream::new(&bytes)
        .map_err(|e| anyhow!("{shown}: not a readable MCAP log: {e}"))?
    {
        m.map_err(|e| anyhow!("{shown}: damaged MCAP log: {e}"))?;
        n += 1;
    }
    if n == 0 {
        return Err(anyhow!("{shown}: the log holds no messages"));
    }
    Ok(bytes)
}

/// Check that `url` (`ws://HOST:PORT`) is a Foxglove WebSocket server: it accepts the
/// subprotocol and sends its `serverInfo`, within two seconds.
///
/// # Errors
/// It does not answer so.
pub fn probe_live(url: &str) -> Result<()> {
    let rest = url
        .strip_prefix("ws://")
        .ok_or_else(|| anyhow!("{url}: expected ws://HOST:PORT"))?;
    let hostport = rest.trim_end_matches('/');
    let addr: SocketAddr = hostport
        .to_socket_addrs()
        .map_err(|e| anyhow!("{url}: not an address: {e}"))?
        .next()
        .ok_or_else(|| anyhow!("{url}: not an address"))?;
    let timeout = Duration::from_secs(2);
    let stream = TcpStream::connect_timeout(&addr, timeout)
        .map_err(|e| anyhow!("{url}: does not answer: {e}"))?;
    stream.set_read_timeout(Some(timeout))?;
    stream.set_write_timeout(Some(timeout))?;
    let mut request = tungstenite::client::IntoClientRequest::into_client_request(url)
        .map_err(|e| anyhow!("{url}: {e}"))?;
    request.headers_mut().insert(
        "Sec-WebSocket-Protocol",
        tungstenite::http::HeaderValue::from_static(SUBPROTOCOL),
    );
    let (mut ws, _) = tungstenite::client::client(request, stream)
        .map_err(|e| anyhow!("{url}: not a Foxglove WebSocket server ({SUBPROTOCOL}): {e}"))?;
    let first = ws
        .read()
        .map_err(|e| anyhow!("{url}: sent nothing after the handshake: {e}"))?;
    let info: Option<serde_json::Value> = first
        .to_text()
        .ok()
        .and_then(|t| serde_json::from_str(t).ok());
    if info
        .as_ref()
        .and_then(|v| v.get("op"))
        .and_then(|o| o.as_str())
        != Some("serverInfo")
    {
        return Err(anyhow!(
            "{url}: not a Foxglove WebSocket server: its first message is not serverInfo"
        ));
    }
    let _ = ws.close(None);
    Ok(())
}

/// A response of `body` typed `kind`, never cached (a page reloaded after a new run must not
/// show the old one).
fn typed(body: Vec<u8>, kind: &str) -> Response<Cursor<Vec<u8>>> {
    let headers = [("Content-Type", kind), ("Cache-Control", "no-store")]
        .iter()
        .filter_map(|(n, v)| Header::from_bytes(n.as_bytes(), v.as_bytes()).ok())
        .collect();
    let len = body.len();
    Response::new(200.into(), headers, Cursor::new(body), Some(len), None)
}

/// `uvs-cli view`.
///
/// # Errors
/// The log cannot be read, the live server does not answer, or the port cannot be listened on.
pub fn view(args: &ViewArgs) -> Result<Outcome> {
    let source = if args.source.starts_with("ws://") {
        probe_live(&args.source)?;
        Source::Live {
            url: args.source.trim_end_matches('/').to_string(),
        }
    } else if args.source.contains("://") {
        return Err(anyhow!(
            "{}: expected a log file or ws://HOST:PORT",
            args.source
        ));
    } else {
        let path = Path::new(&args.source);
        let bytes = read_log(path)?;
        let name = path.display().to_string();
        Source::Log { name, bytes }
    };
    let server = Server::http(("127.0.0.1", args.port))
        .map_err(|e| anyhow!("--port {}: cannot listen on 127.0.0.1: {e}", args.port))?;
    let port = server.server_addr().to_ip().map_or(args.port, |a| a.port());
    let config = match &source {
        Source::Log { name, bytes } => {
            json!({"kind": "log", "url": "/run.mcap", "name": name, "bytes": bytes.len()})
        }
        Source::Live { url } => json!({"kind": "live", "url": url, "name": url}),
    };
    let shown = match &source {
        Source::Log { name, .. } => name.clone(),
        Source::Live { url } => url.clone(),
    };
    out!("view: http://127.0.0.1:{port}/ shows {shown} (Ctrl-C to stop)");
    let _ = std::io::stdout().flush();
    let interrupt = interrupt_flag();
    while !interrupt.load(Ordering::SeqCst) {
        let request = match server.recv_timeout(Duration::from_millis(200)) {
            Ok(Some(r)) => r,
            Ok(None) => continue,
            Err(e) => return Err(anyhow!("view: the page's server stopped: {e}")),
        };
        let path = request.url().split('?').next().unwrap_or("/").to_string();
        let response = match (path.as_str(), &source) {
            ("/" | "/index.html", _) => typed(INDEX_HTML.into(), "text/html; charset=utf-8"),
            ("/viewer.js", _) => typed(VIEWER_JS.into(), "text/javascript; charset=utf-8"),
            ("/deps.js", _) => typed(DEPS_JS.to_vec(), "text/javascript; charset=utf-8"),
            ("/licenses.txt", _) => typed(LICENSES.into(), "text/plain; charset=utf-8"),
            ("/source.json", _) => typed(config.to_string().into_bytes(), "application/json"),
            ("/run.mcap", Source::Log { bytes, .. }) => {
                typed(bytes.clone(), "application/octet-stream")
            }
            _ => {
                let body = b"not found".to_vec();
                Response::new(404.into(), vec![], Cursor::new(body), Some(9), None)
            }
        };
        // A page that went away mid-response is not the server's failure.
        let _ = request.respond(response);
    }
    Ok(Outcome::Done)
}
