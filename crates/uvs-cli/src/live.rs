//! The live channels of `simulate --live` and `run --live`: the log's messages served over the
//! Foxglove WebSocket protocol while the run goes on.
//!
//! The server is the `foxglove` crate's. It serves the log's own topics and schemas: `/tf`,
//! `/scene`, `/uvs/events`, `/uvs/camera`, the camera images where there are any, and `/uvs/tick`
//! decimated to [`TICK_HZ`]. The messages are the bytes the MCAP writer thread has just encoded,
//! handed on from that thread ([`LiveTap::forward`]), so the control loop never waits for a viewer.
//! The server queues at most [`BACKLOG`] messages per client and drops the oldest when a client
//! falls behind; the log is written in full regardless.

use std::net::SocketAddr;
use std::sync::Arc;

use foxglove::{Context, PartialMetadata, RawChannel, Schema, WebSocketServerHandle};

/// Rate of the live `/uvs/tick` (Hz): the log has every tick, a viewer needs a few per frame.
pub const TICK_HZ: f64 = 30.0;

/// Messages the server holds per client before it drops the oldest (about 4 s of all topics).
pub const BACKLOG: usize = 512;

/// Topics served live, with the least time between two messages (s; 0: every message).
fn live_interval_s(topic: &str) -> Option<f64> {
    match topic {
        "/uvs/tick" => Some(1.0 / TICK_HZ),
        "/tf" | "/scene" | "/uvs/events" | "/uvs/camera" | "/uvs/run" | "/uvs/summary" => Some(0.0),
        t if t.starts_with("/camera/") => Some(0.0),
        _ => None,
    }
}

/// A running live server.
pub struct LiveServer {
    ctx: Arc<Context>,
    handle: Option<WebSocketServerHandle>,
    addr: SocketAddr,
}

/// Parse `HOST:PORT` for `--live`: an IP address (a name would need a resolver and could reach
/// beyond the machine unnoticed).
///
/// # Errors
/// The text is not an address with a port.
pub fn parse_addr(text: &str) -> Result<SocketAddr, String> {
    text.parse::<SocketAddr>()
        .map_err(|_| format!("{text}: expected IP:PORT, e.g. 127.0.0.1:8765"))
}

impl LiveServer {
    /// Listen on `addr` (port 0: any free port, see [`Self::addr`]).
    ///
    /// # Errors
    /// The address cannot be listened on (in use, not this machine's).
    pub fn start(addr: SocketAddr) -> Result<Self, String> {
        // A TCP bind first, for a plain reason ("address in use") before the server's own.
        std::net::TcpListener::bind(addr).map_err(|e| format!("cannot listen on {addr}: {e}"))?;
        let ctx = Context::new();
        let handle = foxglove::WebSocketServer::new()
            .name("uvs")
            .bind(addr.ip().to_string(), addr.port())
            .message_backlog_size(BACKLOG)
            .context(&ctx)
            .start_blocking()
            .map_err(|e| format!("cannot listen on {addr}: {e}"))?;
        let addr = SocketAddr::new(addr.ip(), handle.port());
        Ok(Self {
            ctx,
            handle: Some(handle),
            addr,
        })
    }

    /// The address it listens on.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Viewers connected now.
    pub fn clients(&self) -> usize {
        self.handle
            .as_ref()
            .map_or(0, WebSocketServerHandle::client_count)
    }

    /// A tap for the log's writer thread; channels are added as the log declares them.
    pub fn tap(&self) -> LiveTap {
        LiveTap {
            ctx: self.ctx.clone(),
            channels: Vec::new(),
        }
    }

    /// Stop serving (connected viewers are closed); dropping the server does the same.
    pub fn stop(self) {}
}

impl Drop for LiveServer {
    fn drop(&mut self) {
        if let Some(h) = self.handle.take() {
            h.stop().wait_blocking();
        }
    }
}

struct LiveChannel {
    raw: Arc<RawChannel>,
    every_s: f64,
    next_s: f64,
}

/// The log's channels on the live server, indexed by their MCAP channel id.
pub struct LiveTap {
    ctx: Arc<Context>,
    channels: Vec<Option<LiveChannel>>,
}

impl LiveTap {
    /// Serve the log's channel `id` live if its topic is one of the live topics.
    ///
    /// # Errors
    /// The server refused the channel (a topic declared twice).
    pub fn add(
        &mut self,
        id: u16,
        topic: &str,
        schema: &str,
        schema_json: &[u8],
    ) -> Result<(), String> {
        let Some(every_s) = live_interval_s(topic) else {
            return Ok(());
        };
        let raw = self
            .ctx
            .channel_builder(topic)
            .message_encoding("json")
            .schema(Schema::new(schema, "jsonschema", schema_json.to_vec()))
            .build_raw()
            .map_err(|e| format!("live channel {topic}: {e}"))?;
        let i = usize::from(id);
        if self.channels.len() <= i {
            self.channels.resize_with(i + 1, || None);
        }
        self.channels[i] = Some(LiveChannel {
            raw,
            every_s,
            next_s: f64::NEG_INFINITY,
        });
        Ok(())
    }

    /// Hand the message `data` of channel `id` at `t_s` (simulated time) to the viewers, unless
    /// its channel is not live or its rate is reached. Never waits.
    pub fn forward(&mut self, id: u16, t_s: f64, data: &[u8]) {
        let Some(Some(c)) = self.channels.get_mut(usize::from(id)) else {
            return;
        };
        if t_s < c.next_s {
            return;
        }
        c.next_s = t_s + c.every_s;
        let log_time = (t_s.max(0.0) * 1e9).round() as u64;
        c.raw.log_with_meta(
            data,
            PartialMetadata {
                log_time: Some(log_time),
            },
        );
    }
}
