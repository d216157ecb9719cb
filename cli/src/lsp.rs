//! `weft lsp`: a language server over stdio for material `.toml` files (lsp-server and
//! lsp-types, no async runtime). A thin transport over `weft_compiler::ide`: diagnostics on open
//! and change (debounced, across the `extends` chain, with their stable codes), hover,
//! completion, go to definition and document symbols. Positions are UTF-16 code units, as LSP
//! requires by default; inside the `'''` strings they are positions in the `.toml` file.

use crate::Failure;
use lsp_server::{Connection, Message, Notification, Request, Response};
use lsp_types as lt;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::str::FromStr;
use std::time::Duration;
use weft_compiler::diag::{Code, Diagnostic, FileId, Severity, SourceMap};
use weft_compiler::ide::{self, Analysis, CompletionKind, SymbolKind};

/// Quiet time after an edit before the document is analysed again.
const DEBOUNCE: Duration = Duration::from_millis(150);

fn fail(message: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, message)], sources: None }
}

/// One open document.
struct Document {
    path: PathBuf,
    text: String,
    /// Analysis of `text`, once it has been analysed since the last change.
    current: Option<Rc<Analysis>>,
    /// The latest analysis whose code parsed (for completion while one types: the text then
    /// rarely parses).
    good: Option<Rc<Analysis>>,
}

struct Server {
    connection: Connection,
    docs: HashMap<String, Document>,
    /// Documents changed and not analysed yet.
    dirty: HashSet<String>,
    /// For each document, the files it last published diagnostics for.
    published: HashMap<String, HashSet<String>>,
}

/// Largest message body read (a 1 MB material is far below it); a larger one is skipped.
const MAX_BODY: u64 = 64 << 20;

/// Writes one framed JSON-RPC message to stdout (whole, under stdout's lock, so that the
/// reader's error replies never interleave with the writer's messages).
fn write_frame(body: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    write!(out, "Content-Length: {}\r\n\r\n", body.len())?;
    out.write_all(body)?;
    out.flush()
}

/// Answers input that is no JSON-RPC message with a JSON-RPC error (`id` null unless the
/// message had one), as JSON-RPC 2.0 asks.
fn reply_error(id: serde_json::Value, code: i32, message: String) {
    let v = serde_json::json!({"jsonrpc": "2.0", "id": id, "error": {"code": code, "message": message}});
    let _ = write_frame(v.to_string().as_bytes());
}

/// The stdio transport: like `Connection::stdio`, but a malformed frame or body (bad JSON, a
/// missing or huge Content-Length, a message of no known shape) is answered with an error and
/// skipped instead of ending the session. Returns the connection and the writer thread.
fn stdio_connection() -> (Connection, std::thread::JoinHandle<()>) {
    let (to_writer, from_server) = crossbeam_channel::unbounded::<Message>();
    let (to_server, from_reader) = crossbeam_channel::unbounded::<Message>();
    let writer = std::thread::spawn(move || write_messages(from_server));
    std::thread::spawn(move || read_messages(to_server));
    (Connection { sender: to_writer, receiver: from_reader }, writer)
}

/// The writer thread: each message the server sends, framed on stdout, until stdout closes.
fn write_messages(from_server: crossbeam_channel::Receiver<Message>) {
    for m in from_server {
        let Ok(body) = serde_json::to_vec(&m) else { continue };
        // `Message` serialises without the protocol version; add it.
        let body = match serde_json::from_slice::<serde_json::Value>(&body) {
            Ok(serde_json::Value::Object(mut o)) => {
                o.insert("jsonrpc".into(), "2.0".into());
                serde_json::Value::Object(o).to_string().into_bytes()
            }
            _ => body,
        };
        if write_frame(&body).is_err() {
            return;
        }
    }
}

/// The reader thread: each well-formed message on stdin to the server, each malformed one
/// answered with an error, until stdin ends or the server hangs up.
fn read_messages(to_server: crossbeam_channel::Sender<Message>) {
    let mut input = std::io::BufReader::new(std::io::stdin().lock());
    loop {
        let body = match read_frame(&mut input) {
            Frame::Body(body) => body,
            Frame::Skipped => continue,
            Frame::End => return,
        };
        match parse_message(&body) {
            Ok(m) => {
                if to_server.send(m).is_err() {
                    return;
                }
            }
            Err((id, code, message)) => reply_error(id, code, message),
        }
    }
}

/// What one frame of stdin held.
enum Frame {
    Body(Vec<u8>),
    /// A frame without a usable length, or too long, answered with an error.
    Skipped,
    /// Stdin ended (or cannot be read).
    End,
}

fn read_frame(input: &mut impl std::io::BufRead) -> Frame {
    use std::io::Read;
    let Some(length) = content_length(input) else { return Frame::End };
    let Some(length) = length else {
        reply_error(serde_json::Value::Null, -32700, "a message without a valid Content-Length".into());
        return Frame::Skipped;
    };
    if length > MAX_BODY {
        let skipped = std::io::copy(&mut input.take(length), &mut std::io::sink());
        reply_error(serde_json::Value::Null, -32600, format!("a message of {length} bytes; the limit is {MAX_BODY}"));
        return if skipped.map_or(true, |n| n < length) { Frame::End } else { Frame::Skipped };
    }
    let mut body = vec![0; length as usize];
    match input.read_exact(&mut body) {
        Ok(()) => Frame::Body(body),
        Err(_) => Frame::End,
    }
}

/// Reads a frame's header lines up to the blank line after them: the Content-Length they
/// give, if valid; `None` where stdin ends first.
fn content_length(input: &mut impl std::io::BufRead) -> Option<Option<u64>> {
    let mut length: Option<u64> = None;
    let mut saw_header = false;
    loop {
        let mut line = String::new();
        match input.read_line(&mut line) {
            Ok(0) | Err(_) => return None,
            Ok(_) => {}
        }
        let line = line.trim_end();
        if line.is_empty() {
            if saw_header {
                return Some(length);
            }
            continue;
        }
        saw_header = true;
        if let Some((name, value)) = line.split_once(':') {
            if name.trim().eq_ignore_ascii_case("content-length") {
                length = value.trim().parse().ok();
            }
        }
    }
}

/// A frame's body as a message, or the error to answer it with (id, code, message).
fn parse_message(body: &[u8]) -> Result<Message, (serde_json::Value, i32, String)> {
    let v = serde_json::from_slice::<serde_json::Value>(body)
        .map_err(|e| (serde_json::Value::Null, -32700, format!("not JSON: {e}")))?;
    let id = || v.get("id").filter(|i| i.is_number() || i.is_string()).cloned().unwrap_or_default();
    // A request or notification names its method; a response has a result or an error
    // (serde alone would take anything with an `id` for a response).
    let known_shape = match (v.get("method"), v.get("id")) {
        (Some(m), _) => m.is_string(),
        (None, Some(_)) => v.get("result").is_some() || v.get("error").is_some(),
        (None, None) => false,
    };
    if !known_shape {
        return Err((id(), -32600, "not a JSON-RPC request, notification or response".into()));
    }
    serde_json::from_value::<Message>(v.clone()).map_err(|e| (id(), -32600, format!("not a JSON-RPC message: {e}")))
}

/// Runs the server on stdin/stdout until the client says `exit`.
pub fn run() -> Result<(), Failure> {
    let (connection, writer) = stdio_connection();
    let capabilities = lt::ServerCapabilities {
        text_document_sync: Some(lt::TextDocumentSyncCapability::Kind(lt::TextDocumentSyncKind::FULL)),
        hover_provider: Some(lt::HoverProviderCapability::Simple(true)),
        completion_provider: Some(lt::CompletionOptions {
            trigger_characters: Some(vec![".".into(), "=".into()]),
            ..Default::default()
        }),
        definition_provider: Some(lt::OneOf::Left(true)),
        document_symbol_provider: Some(lt::OneOf::Left(true)),
        ..Default::default()
    };
    let caps = serde_json::to_value(capabilities).map_err(|e| fail(e.to_string()))?;
    connection.initialize(caps).map_err(|e| fail(format!("language server: {e}")))?;
    let mut server = Server { connection, docs: HashMap::new(), dirty: HashSet::new(), published: HashMap::new() };
    server.main_loop()?;
    drop(server);
    // Everything sent is written before the process ends; a client that closed its end first
    // (after `exit`, or instead of it) has ended the session, which is no error.
    let _ = writer.join();
    Ok(())
}

impl Server {
    fn main_loop(&mut self) -> Result<(), Failure> {
        loop {
            let message = if self.dirty.is_empty() {
                match self.connection.receiver.recv() {
                    Ok(m) => Some(m),
                    Err(_) => return Ok(()),
                }
            } else {
                match self.connection.receiver.recv_timeout(DEBOUNCE) {
                    Ok(m) => Some(m),
                    Err(crossbeam_timeout) if crossbeam_timeout.is_timeout() => None,
                    Err(_) => return Ok(()),
                }
            };
            match message {
                None => {
                    let dirty: Vec<String> = self.dirty.drain().collect();
                    for uri in dirty {
                        self.analyse(&uri);
                        self.publish(&uri);
                    }
                }
                Some(Message::Request(req)) => {
                    // After `shutdown`, a client that closes the pipe instead of sending `exit`
                    // has still ended the session as asked.
                    if self.connection.handle_shutdown(&req).unwrap_or(true) {
                        return Ok(());
                    }
                    let response = self.request(req);
                    self.send(Message::Response(response));
                }
                Some(Message::Notification(n)) => self.notification(n),
                Some(Message::Response(_)) => {}
            }
        }
    }

    fn send(&self, m: Message) {
        let _ = self.connection.sender.send(m);
    }

    fn notification(&mut self, n: Notification) {
        use lt::notification::Notification as _;
        match n.method.as_str() {
            lt::notification::DidOpenTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lt::DidOpenTextDocumentParams>(n.params) {
                    let uri = p.text_document.uri.as_str().to_string();
                    let path = path_of(&uri);
                    self.docs
                        .insert(uri.clone(), Document { path, text: p.text_document.text, current: None, good: None });
                    // Diagnostics at once on open; debounced on change.
                    self.analyse(&uri);
                    self.publish(&uri);
                }
            }
            lt::notification::DidChangeTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lt::DidChangeTextDocumentParams>(n.params) {
                    let uri = p.text_document.uri.as_str().to_string();
                    if let (Some(doc), Some(change)) = (self.docs.get_mut(&uri), p.content_changes.into_iter().last()) {
                        doc.text = change.text;
                        doc.current = None;
                        self.dirty.insert(uri);
                    }
                }
            }
            lt::notification::DidSaveTextDocument::METHOD => {
                // A saved parent changes its children: analyse every open document again.
                let all: Vec<String> = self.docs.keys().cloned().collect();
                self.dirty.extend(all);
            }
            lt::notification::DidCloseTextDocument::METHOD => {
                if let Ok(p) = serde_json::from_value::<lt::DidCloseTextDocumentParams>(n.params) {
                    let uri = p.text_document.uri.as_str().to_string();
                    self.docs.remove(&uri);
                    self.dirty.remove(&uri);
                    for file in self.published.remove(&uri).unwrap_or_default() {
                        self.publish_for(&file, Vec::new());
                    }
                }
            }
            _ => {}
        }
    }

    /// Analyses `uri` if it changed since its last analysis.
    fn analyse(&mut self, uri: &str) {
        let Some(doc) = self.docs.get_mut(uri) else { return };
        if doc.current.is_none() {
            // A bug in the compiler must not take the editor's server down with it.
            let analysed = std::panic::catch_unwind(|| ide::analyze(&doc.path, &doc.text, true));
            let a = Rc::new(analysed.unwrap_or_else(|_| {
                let mut sources = SourceMap::new();
                let file = sources.add(doc.path.display().to_string(), doc.text.as_str());
                let d = Diagnostic::internal("internal compiler error while analysing this file; please report it");
                Analysis { sources, file, diagnostics: vec![d], material: None, program: None }
            }));
            let parsed = a.program.is_some()
                && !a.diagnostics.iter().any(|d| {
                    d.severity == Severity::Internal || (Code::SyntaxError..=Code::NotCallable).contains(&d.code)
                });
            if parsed {
                doc.good = Some(a.clone());
            }
            doc.current = Some(a);
        }
        self.dirty.remove(uri);
    }

    fn publish(&mut self, uri: &str) {
        let Some(a) = self.docs.get(uri).and_then(|d| d.current.as_ref()) else { return };
        let mut by_file: HashMap<String, Vec<lt::Diagnostic>> = HashMap::new();
        by_file.insert(uri.to_string(), Vec::new());
        for d in &a.diagnostics {
            let primary = d.labels.iter().find(|l| l.primary).or(d.labels.first());
            let place = primary.and_then(|l| a.sources.locate(l.span));
            let (file_uri, range) = match place {
                Some((file, range)) if file == a.file => (uri.to_string(), lsp_range(a.sources.text(file), &range)),
                Some((file, range)) => (uri_of(&a.sources, file), lsp_range(a.sources.text(file), &range)),
                None => (uri.to_string(), lt::Range::default()),
            };
            let j = d.to_json(&a.sources);
            let mut message = j.message.clone();
            for n in j.notes.iter().chain(j.help.iter()) {
                message.push('\n');
                message.push_str(n);
            }
            let related: Vec<lt::DiagnosticRelatedInformation> = d
                .labels
                .iter()
                .filter(|l| !l.primary && !l.message.is_empty())
                .filter_map(|l| {
                    let (file, range) = a.sources.locate(l.span)?;
                    Some(lt::DiagnosticRelatedInformation {
                        location: lt::Location {
                            uri: lt::Uri::from_str(&uri_of(&a.sources, file)).ok()?,
                            range: lsp_range(a.sources.text(file), &range),
                        },
                        message: l.message.clone(),
                    })
                })
                .collect();
            let label = primary.map(|l| l.message.as_str()).filter(|m| !m.is_empty());
            if let Some(label) = label {
                message = format!("{message}\n{label}");
            }
            by_file.entry(file_uri).or_default().push(lt::Diagnostic {
                range,
                severity: Some(match d.severity {
                    Severity::Warning => lt::DiagnosticSeverity::WARNING,
                    _ => lt::DiagnosticSeverity::ERROR,
                }),
                code: Some(lt::NumberOrString::String(j.code.clone())),
                source: Some("weft".into()),
                message,
                related_information: (!related.is_empty()).then_some(related),
                ..Default::default()
            });
        }
        let files: HashSet<String> = by_file.keys().cloned().collect();
        let stale: Vec<String> =
            self.published.get(uri).map(|p| p.difference(&files).cloned().collect()).unwrap_or_default();
        for file in stale {
            self.publish_for(&file, Vec::new());
        }
        for (file, diags) in by_file {
            self.publish_for(&file, diags);
        }
        self.published.insert(uri.to_string(), files);
    }

    fn publish_for(&self, file_uri: &str, diagnostics: Vec<lt::Diagnostic>) {
        use lt::notification::Notification as _;
        let Ok(uri) = lt::Uri::from_str(file_uri) else { return };
        let params = lt::PublishDiagnosticsParams { uri, diagnostics, version: None };
        self.send(Message::Notification(Notification::new(
            lt::notification::PublishDiagnostics::METHOD.to_string(),
            params,
        )));
    }

    fn request(&mut self, req: Request) -> Response {
        use lt::request::Request as _;
        let id = req.id.clone();
        let result = match req.method.as_str() {
            lt::request::HoverRequest::METHOD => self.position_request(req, |a, _doc_uri, offset| {
                let h = a.hover(offset)?;
                serde_json::to_value(lt::Hover {
                    contents: lt::HoverContents::Markup(lt::MarkupContent {
                        kind: lt::MarkupKind::Markdown,
                        value: h.markdown,
                    }),
                    range: Some(lsp_range(a.sources.text(a.file), &h.range)),
                })
                .ok()
            }),
            lt::request::GotoDefinition::METHOD => self.position_request(req, |a, doc_uri, offset| {
                let place = a.definition(offset)?;
                let target = if place.file == a.file { doc_uri.to_string() } else { uri_of(&a.sources, place.file) };
                let uri = lt::Uri::from_str(&target).ok()?;
                let range = lsp_range(a.sources.text(place.file), &place.range);
                serde_json::to_value(lt::GotoDefinitionResponse::Scalar(lt::Location { uri, range })).ok()
            }),
            lt::request::Completion::METHOD => {
                let params = serde_json::from_value::<lt::CompletionParams>(req.params.clone()).ok();
                let uri = params.as_ref().map(|p| p.text_document_position.text_document.uri.as_str().to_string());
                let uri = uri.unwrap_or_default();
                self.analyse(&uri);
                match (self.docs.get(&uri), params) {
                    (Some(doc), Some(p)) => {
                        let offset = byte_offset(&doc.text, p.text_document_position.position);
                        let known = doc.good.as_deref().or(doc.current.as_deref());
                        let items: Vec<lt::CompletionItem> = known
                            .map(|k| ide::completions(k, &doc.text, offset))
                            .unwrap_or_default()
                            .into_iter()
                            .map(|c| lt::CompletionItem {
                                label: c.label,
                                kind: Some(completion_kind(c.kind)),
                                detail: (!c.detail.is_empty()).then_some(c.detail),
                                ..Default::default()
                            })
                            .collect();
                        serde_json::to_value(lt::CompletionResponse::Array(items)).ok()
                    }
                    _ => None,
                }
            }
            lt::request::DocumentSymbolRequest::METHOD => {
                let uri = serde_json::from_value::<lt::DocumentSymbolParams>(req.params)
                    .map(|p| p.text_document.uri.as_str().to_string())
                    .unwrap_or_default();
                self.analyse(&uri);
                self.docs.get(&uri).and_then(|d| d.current.as_deref().or(d.good.as_deref())).and_then(|a| {
                    let text = a.sources.text(a.file);
                    let symbols: Vec<lt::DocumentSymbol> = a.symbols().into_iter().map(|s| symbol(text, s)).collect();
                    serde_json::to_value(lt::DocumentSymbolResponse::Nested(symbols)).ok()
                })
            }
            other => {
                return Response::new_err(
                    id,
                    lsp_server::ErrorCode::MethodNotFound as i32,
                    format!("weft lsp does not handle `{other}`"),
                )
            }
        };
        Response::new_ok(id, result.unwrap_or(serde_json::Value::Null))
    }

    /// A request at a position of a document, answered by `answer(analysis, document URI,
    /// byte offset)` from its current analysis (or the last good one when the current text
    /// does not load).
    fn position_request(
        &mut self,
        req: Request,
        answer: impl Fn(&Analysis, &str, usize) -> Option<serde_json::Value>,
    ) -> Option<serde_json::Value> {
        let p = serde_json::from_value::<lt::TextDocumentPositionParams>(req.params).ok()?;
        let uri = p.text_document.uri.as_str().to_string();
        self.analyse(&uri);
        let doc = self.docs.get(&uri)?;
        let offset = byte_offset(&doc.text, p.position);
        let current = doc.current.as_deref().filter(|a| a.material.is_some());
        answer(current.or(doc.good.as_deref())?, &uri, offset)
    }
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` must be written, though deprecated.
fn symbol(text: &str, s: ide::Symbol) -> lt::DocumentSymbol {
    lt::DocumentSymbol {
        name: s.name,
        detail: (!s.detail.is_empty()).then_some(s.detail),
        kind: match s.kind {
            SymbolKind::Material => lt::SymbolKind::MODULE,
            SymbolKind::Param => lt::SymbolKind::PROPERTY,
            SymbolKind::Texture => lt::SymbolKind::FIELD,
            SymbolKind::Feature => lt::SymbolKind::ENUM,
            SymbolKind::Pass => lt::SymbolKind::EVENT,
            SymbolKind::Function => lt::SymbolKind::FUNCTION,
            SymbolKind::Struct => lt::SymbolKind::STRUCT,
        },
        tags: None,
        deprecated: None,
        range: lsp_range(text, &s.range),
        selection_range: lsp_range(text, &s.selection),
        children: Some(s.children.into_iter().map(|c| symbol(text, c)).collect()),
    }
}

fn completion_kind(k: CompletionKind) -> lt::CompletionItemKind {
    match k {
        CompletionKind::Local => lt::CompletionItemKind::VARIABLE,
        CompletionKind::Param => lt::CompletionItemKind::PROPERTY,
        CompletionKind::Texture => lt::CompletionItemKind::FIELD,
        CompletionKind::Function => lt::CompletionItemKind::FUNCTION,
        CompletionKind::Builtin => lt::CompletionItemKind::FUNCTION,
        CompletionKind::Type => lt::CompletionItemKind::STRUCT,
        CompletionKind::Feature => lt::CompletionItemKind::ENUM,
        CompletionKind::FeatureValue => lt::CompletionItemKind::ENUM_MEMBER,
        CompletionKind::Field => lt::CompletionItemKind::FIELD,
        CompletionKind::Keyword => lt::CompletionItemKind::KEYWORD,
        CompletionKind::Key => lt::CompletionItemKind::PROPERTY,
    }
}

/// The LSP position (line, UTF-16 column) of byte `offset` of `text`.
fn lsp_position(text: &str, offset: usize) -> lt::Position {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[..line_start].matches('\n').count() as u32;
    let character = text[line_start..offset].encode_utf16().count() as u32;
    lt::Position { line, character }
}

fn lsp_range(text: &str, range: &std::ops::Range<usize>) -> lt::Range {
    lt::Range { start: lsp_position(text, range.start), end: lsp_position(text, range.end) }
}

/// The byte offset of an LSP position in `text` (clamped to the line and the text).
fn byte_offset(text: &str, p: lt::Position) -> usize {
    let mut start = 0;
    for _ in 0..p.line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line = &text[start..text[start..].find('\n').map_or(text.len(), |i| start + i)];
    let mut units = 0u32;
    for (i, c) in line.char_indices() {
        if units >= p.character {
            return start + i;
        }
        units += c.len_utf16() as u32;
    }
    start + line.len()
}

/// The file path a `file://` URI names (percent-decoded); other schemes keep their text.
fn path_of(uri: &str) -> PathBuf {
    let Some(rest) = uri.strip_prefix("file://") else { return PathBuf::from(uri) };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let Ok(b) = u8::from_str_radix(&rest[i + 1..i + 3], 16) {
                out.push(b);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    PathBuf::from(String::from_utf8_lossy(&out).into_owned())
}

/// The `file://` URI of `path` (made absolute; bytes outside the unreserved set encoded).
fn uri_of_path(path: &Path) -> String {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().map(|d| d.join(path)).unwrap_or_else(|_| path.to_path_buf())
    };
    let mut s = String::from("file://");
    for b in abs.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

/// The URI of a file of an analysis. Built-in files (`weft:standard`, `weft:prelude`, the
/// `weft:` modules) are
/// written once to the user's cache directory, so that an editor can open them.
fn uri_of(sources: &SourceMap, file: FileId) -> String {
    let name = sources.name(file);
    match name.strip_prefix("weft:") {
        None => uri_of_path(Path::new(name)),
        Some(builtin) => {
            let material = weft_compiler::material::BUILTINS.iter().any(|(n, _)| *n == builtin);
            let ext = if material { "toml" } else { "weft" };
            let dir = std::env::var_os("XDG_CACHE_HOME")
                .map(PathBuf::from)
                .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
                .unwrap_or_else(std::env::temp_dir)
                .join(format!("weft-{}", env!("CARGO_PKG_VERSION")));
            let path = dir.join(format!("{builtin}.{ext}"));
            let text = sources.text(file);
            if std::fs::read_to_string(&path).ok().as_deref() != Some(text) {
                let _ = std::fs::create_dir_all(&dir);
                // Written to a temporary file and renamed: another server may read it.
                if let Ok(tmp) = tempfile::NamedTempFile::new_in(&dir) {
                    if std::fs::write(tmp.path(), text).is_ok() {
                        let _ = tmp.persist(&path);
                    }
                }
            }
            uri_of_path(&path)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_utf16_and_round_trip() {
        let text = "a = 1\n# é𝄞x\nlast";
        let x = text.find('x').expect("x");
        let p = lsp_position(text, x);
        assert_eq!((p.line, p.character), (1, 5), "# (1) space (1) é (1) 𝄞 (2 units)");
        assert_eq!(byte_offset(text, p), x);
        assert_eq!(byte_offset(text, lt::Position { line: 9, character: 0 }), text.len());
        assert_eq!(byte_offset(text, lt::Position { line: 0, character: 99 }), 5);
    }

    #[test]
    fn file_uris_round_trip_with_escapes() {
        let p = Path::new("/tmp/a dir/ü.toml");
        let uri = uri_of_path(p);
        assert_eq!(uri, "file:///tmp/a%20dir/%C3%BC.toml");
        assert_eq!(path_of(&uri), p);
    }
}
