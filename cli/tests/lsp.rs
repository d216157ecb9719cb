//! `weft lsp` driven over stdio with JSON-RPC, as an editor drives it: diagnostics on open,
//! change and across the `extends` chain; hover; completion; go to definition; document
//! symbols; shutdown. Positions are LSP's (0-based lines, UTF-16 columns).

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::Duration;

struct Client {
    child: Child,
    stdin: ChildStdin,
    messages: Receiver<Value>,
    next_id: u64,
}

impl Client {
    fn start(cache: &Path) -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_weft"))
            .arg("lsp")
            .env("XDG_CACHE_HOME", cache)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("start weft lsp");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, messages) = channel();
        std::thread::spawn(move || {
            let mut r = BufReader::new(stdout);
            loop {
                let mut length = None;
                loop {
                    let mut line = String::new();
                    if r.read_line(&mut line).unwrap_or(0) == 0 {
                        return;
                    }
                    let line = line.trim_end();
                    if line.is_empty() {
                        break;
                    }
                    if let Some(n) = line.strip_prefix("Content-Length: ") {
                        length = n.parse::<usize>().ok();
                    }
                }
                let mut body = vec![0; length.expect("Content-Length header")];
                if r.read_exact(&mut body).is_err() {
                    return;
                }
                let v: Value = serde_json::from_slice(&body).expect("JSON-RPC body");
                if tx.send(v).is_err() {
                    return;
                }
            }
        });
        Client { child, stdin, messages, next_id: 1 }
    }

    fn send(&mut self, v: Value) {
        let body = v.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write to the server");
        self.stdin.flush().expect("flush");
    }

    fn send_raw(&mut self, bytes: &[u8]) {
        self.stdin.write_all(bytes).expect("write to the server");
        self.stdin.flush().expect("flush");
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// The first message that `pick` accepts (others are dropped), within 20 s.
    fn wait(&mut self, what: &str, pick: impl Fn(&Value) -> bool) -> Value {
        let deadline = std::time::Instant::now() + Duration::from_secs(20);
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            match self.messages.recv_timeout(left) {
                Ok(v) if pick(&v) => return v,
                Ok(_) => {}
                Err(_) => panic!("no {what} from weft lsp within 20 s"),
            }
        }
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        let r = self.wait(method, |v| v["id"] == id);
        assert!(r.get("error").is_none(), "{method}: {r}");
        r["result"].clone()
    }

    fn diagnostics_for(&mut self, uri: &str) -> Vec<Value> {
        let v = self.wait(&format!("diagnostics for {uri}"), |v| {
            v["method"] == "textDocument/publishDiagnostics" && v["params"]["uri"] == uri
        });
        v["params"]["diagnostics"].as_array().cloned().unwrap_or_default()
    }
}

fn uri(path: &Path) -> String {
    format!("file://{}", path.display())
}

/// The LSP position of the first `needle` in `text`, `skip` bytes into the match (ASCII text).
fn pos(text: &str, needle: &str, skip: usize) -> Value {
    let at = text.find(needle).unwrap_or_else(|| panic!("`{needle}` in the text")) + skip;
    let line = text[..at].matches('\n').count();
    let col = at - text[..at].rfind('\n').map_or(0, |i| i + 1);
    json!({"line": line, "character": col})
}

const CLOTH: &str = r#"[material]
name = "cloth"
extends = "weft:standard"

[params.sheen]
type = "f32"
default = 0.5
range = [0.0, 1.0]
doc = "How much the fibres catch grazing light."

[features.weave]
values = ["plain", "twill"]

[code]
surface = '''
fn surface(s: inout Surface) {
    let n = normalize(s.normal);
    s.alpha = sheen * n.z;
    if feature.weave == twill {
        s.alpha = shen;
    }
}
'''
"#;

#[test]
fn a_language_server_an_editor_can_use() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path().canonicalize().expect("canonical");
    let cloth = dir.join("cloth.toml");
    std::fs::write(&cloth, CLOTH).expect("write");
    let cloth_uri = uri(&cloth);
    let mut c = Client::start(&dir.join("cache"));
    let init = c.request("initialize", json!({"processId": null, "rootUri": null, "capabilities": {}}));
    let caps = &init["capabilities"];
    for cap in ["hoverProvider", "completionProvider", "definitionProvider", "documentSymbolProvider"] {
        assert!(!caps[cap].is_null(), "capability {cap}: {init}");
    }
    c.notify("initialized", json!({}));

    // Diagnostics on open: the stable code, the exact place inside the ''' string.
    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": cloth_uri, "languageId": "toml", "version": 1, "text": CLOTH}}),
    );
    let diags = c.diagnostics_for(&cloth_uri);
    assert_eq!(diags.len(), 1, "{diags:?}");
    assert_eq!(diags[0]["code"], "E0301");
    assert_eq!(diags[0]["source"], "weft");
    assert_eq!(diags[0]["range"]["start"], pos(CLOTH, "shen;", 0));
    assert_eq!(diags[0]["range"]["end"], pos(CLOTH, "shen;", 4));
    assert!(diags[0]["message"].as_str().is_some_and(|m| m.contains("did you mean `sheen`?")), "{diags:?}");

    // A fix clears them (debounced).
    let fixed = CLOTH.replace("= shen;", "= sheen;");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": cloth_uri, "version": 2}, "contentChanges": [{"text": fixed}]}),
    );
    assert_eq!(c.diagnostics_for(&cloth_uri), Vec::<Value>::new());

    // Hover: a param's type, range and doc; a builtin's signature; a local's type; a feature.
    let td = json!({"uri": cloth_uri});
    let hover = |c: &mut Client, p: Value| {
        let h = c.request("textDocument/hover", json!({"textDocument": td, "position": p}));
        h["contents"]["value"].as_str().unwrap_or("").to_string()
    };
    let h = hover(&mut c, pos(&fixed, "sheen * n.z", 2));
    assert!(h.contains("param sheen: f32") && h.contains("[0, 1]") && h.contains("grazing light"), "{h}");
    let h = hover(&mut c, pos(&fixed, "normalize(", 3));
    assert!(h.contains("normalize(vec3<f32>) -> vec3<f32>"), "{h}");
    let h = hover(&mut c, pos(&fixed, "n.z", 0));
    assert!(h.contains("let n: vec3<f32>"), "{h}");
    let h = hover(&mut c, pos(&fixed, "weave == twill", 1));
    assert!(h.contains("feature weave: plain | twill"), "{h}");
    let h = hover(&mut c, pos(&fixed, "fn surface", 4));
    assert!(h.contains("fn surface(inout s: Surface)") && h.contains("overrides"), "{h}");
    let h = hover(&mut c, pos(&fixed, "[params.sheen]", 9));
    assert!(h.contains("param sheen"), "on the TOML table: {h}");

    // Completion: struct fields after `.`, feature names and values, names, TOML keys.
    let complete = |c: &mut Client, text: &str, p: Value| -> Vec<String> {
        c.notify(
            "textDocument/didChange",
            json!({"textDocument": {"uri": cloth_uri, "version": 3}, "contentChanges": [{"text": text}]}),
        );
        let r = c.request("textDocument/completion", json!({"textDocument": td, "position": p}));
        r.as_array()
            .map(|a| a.iter().filter_map(|i| i["label"].as_str().map(String::from)).collect())
            .unwrap_or_default()
    };
    let typing = fixed.replace("    s.alpha = sheen * n.z;", "    s.alpha = sheen * n.z;\n    s.");
    let labels = complete(&mut c, &typing, pos(&typing, "    s.\n", 6));
    assert!(labels.contains(&"albedo".to_string()) && labels.contains(&"normal".to_string()), "{labels:?}");
    let typing = fixed.replace("if feature.weave == twill", "if feature.");
    let labels = complete(&mut c, &typing, pos(&typing, "feature. {", 8));
    assert!(labels.contains(&"weave".to_string()) && labels.contains(&"normal_map".to_string()), "{labels:?}");
    let typing = fixed.replace("feature.weave == twill", "feature.weave == ");
    let labels = complete(&mut c, &typing, pos(&typing, "==  {", 3));
    assert_eq!(labels, ["plain", "twill"]);
    let typing = fixed.replace("    s.alpha = sheen * n.z;", "    s.alpha = she");
    let labels = complete(&mut c, &typing, pos(&typing, "= she", 5));
    for want in ["sheen", "n", "s", "normalize", "smoothstep", "Surface", "albedo_map"] {
        assert!(labels.contains(&want.to_string()), "{want} in {labels:?}");
    }
    let typing = fixed.replace("doc = \"How", "ra\ndoc = \"How");
    let labels = complete(&mut c, &typing, pos(&typing, "ra\ndoc", 2));
    assert!(labels.contains(&"range".to_string()) && labels.contains(&"unit".to_string()), "{labels:?}");

    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": cloth_uri, "version": 4}, "contentChanges": [{"text": fixed}]}),
    );
    // Go to definition: a param to its table; a type and a hook into the built-in files.
    let def =
        |c: &mut Client, p: Value| c.request("textDocument/definition", json!({"textDocument": td, "position": p}));
    let d = def(&mut c, pos(&fixed, "sheen * n.z", 1));
    assert_eq!(d["uri"], cloth_uri);
    assert_eq!(d["range"]["start"]["line"], pos(&fixed, "[params.sheen]", 0)["line"]);
    let d = def(&mut c, pos(&fixed, "Surface)", 2));
    let standard = d["uri"].as_str().unwrap_or("").to_string();
    assert!(standard.ends_with("/standard.toml"), "{d}");
    let standard_text = std::fs::read_to_string(standard.trim_start_matches("file://")).expect("Standard was written");
    let line = d["range"]["start"]["line"].as_u64().expect("line") as usize;
    assert!(standard_text.lines().nth(line).is_some_and(|l| l.contains("struct Surface")), "{d}");
    let d = def(&mut c, pos(&fixed, "fn surface", 4));
    assert_eq!(d["uri"].as_str(), Some(standard.as_str()), "{d}");
    let line = d["range"]["start"]["line"].as_u64().expect("line") as usize;
    assert!(standard_text.lines().nth(line).is_some_and(|l| l.contains("fn surface(")), "{d}");
    // The engine's `frame` into the prelude.
    let with_frame = fixed.replace("let n = normalize(s.normal);", "let n = normalize(s.normal) * frame.time;");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": cloth_uri, "version": 5}, "contentChanges": [{"text": with_frame}]}),
    );
    let d = def(&mut c, pos(&with_frame, "frame.time", 1));
    assert!(d["uri"].as_str().is_some_and(|u| u.ends_with("/prelude.weft")), "{d}");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": cloth_uri, "version": 6}, "contentChanges": [{"text": fixed}]}),
    );

    // Document symbols: the material and what it declares.
    let s = c.request("textDocument/documentSymbol", json!({"textDocument": td}));
    assert_eq!(s[0]["name"], "cloth");
    let names: Vec<&str> =
        s[0]["children"].as_array().expect("children").iter().filter_map(|c| c["name"].as_str()).collect();
    assert_eq!(names, ["sheen", "weave", "surface"]);

    // Across the chain: a broken parent is reported in the parent's file.
    let parent = dir.join("base.toml");
    std::fs::write(&parent, "[material]\nname = \"base\"\nextends = \"weft:standard\"\n\n[params.x]\ntype = \"f33\"\n")
        .expect("write");
    let child = dir.join("child.toml");
    let child_text = "[material]\nname = \"child\"\nextends = \"base\"\n";
    std::fs::write(&child, child_text).expect("write");
    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri(&child), "languageId": "toml", "version": 1, "text": child_text}}),
    );
    let diags = c.diagnostics_for(&uri(&parent));
    assert_eq!(diags.len(), 1, "{diags:?}");
    assert_eq!(diags[0]["code"], "E0110");
    assert_eq!(diags[0]["range"]["start"], json!({"line": 5, "character": 7}));

    let r = c.request("shutdown", Value::Null);
    assert!(r.is_null());
    c.notify("exit", Value::Null);
    let status = c.child.wait().expect("wait");
    assert!(status.success(), "weft lsp exits 0 after shutdown and exit");
}

/// A real editor: Debian's Neovim (0.7's built-in LSP client), headless, attached to `weft lsp`
/// on a material with an error, reports the diagnostic at the right line with its code, and
/// shows a hover (cli/tests/editor/nvim_lsp.lua).
#[test]
fn neovim_shows_the_diagnostic_and_a_hover() {
    let nvim = Command::new("nvim").arg("--version").output();
    assert!(
        nvim.as_ref().is_ok_and(|o| o.status.success()),
        "this test needs Neovim 0.7 or later: apt-get install neovim (.ci/run installs it)"
    );
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path().canonicalize().expect("canonical");
    let file = dir.join("cloth.toml");
    std::fs::write(&file, CLOTH).expect("write");
    let out = dir.join("editor.txt");
    let hover = pos(CLOTH, "sheen * n.z", 1);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/editor/nvim_lsp.lua");
    let status = Command::new("nvim")
        .args(["--headless", "-u", "NONE", "-i", "NONE", "-n"])
        .arg("-c")
        .arg(format!("luafile {}", script.display()))
        .env("WEFT_BIN", env!("CARGO_BIN_EXE_weft"))
        .env("WEFT_NVIM_FILE", &file)
        .env("WEFT_NVIM_OUT", &out)
        .env("WEFT_NVIM_HOVER", format!("{}:{}", hover["line"], hover["character"]))
        .env("XDG_CACHE_HOME", dir.join("cache"))
        .env("XDG_STATE_HOME", dir.join("state"))
        .env("XDG_DATA_HOME", dir.join("data"))
        .env("XDG_CONFIG_HOME", dir.join("config"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .status()
        .expect("run nvim");
    assert!(status.success(), "nvim exited with {status}");
    let got = std::fs::read_to_string(&out).expect("the script wrote its report");
    let expected_line = pos(CLOTH, "shen;", 0);
    let want = format!(
        "diag {}:{} E0301 unknown name `shen`",
        expected_line["line"].as_u64().unwrap_or(0) + 1,
        expected_line["character"].as_u64().unwrap_or(0) + 1
    );
    assert!(got.lines().any(|l| l.starts_with(&want)), "expected `{want}` in what Neovim reports:\n{got}");
    assert!(got.lines().any(|l| l.starts_with("hover ") && l.contains("param sheen: f32")), "{got}");
    assert!(!got.contains("\nerror ") && !got.starts_with("error "), "{got}");
}

/// What a careless or hostile client sends: malformed frames and JSON, requests it may not
/// make, positions past the end, documents that are no materials, a 2 MB buffer, a URI that is
/// no file. The server answers each with a JSON-RPC or LSP error or a diagnostic, and stays up.
#[test]
fn the_server_survives_what_clients_send() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mut c = Client::start(tmp.path());
    c.request("initialize", json!({"processId": null, "rootUri": null, "capabilities": {}}));
    c.notify("initialized", json!({}));
    // Frames that are no JSON-RPC: parse errors (id null), or invalid requests with their id.
    c.send_raw(b"Content-Length: 5\r\n\r\n{bad}");
    let r = c.wait("a parse error", |v| v["error"]["code"] == -32700);
    assert!(r["id"].is_null(), "{r}");
    c.send_raw(b"Content-Type: nothing\r\n\r\n");
    c.wait("an error for a frame without Content-Length", |v| v["error"]["code"] == -32700);
    let body = r#"{"id":7,"x":true}"#;
    c.send_raw(format!("Content-Length: {}\r\n\r\n{body}", body.len()).as_bytes());
    let r = c.wait("an invalid request", |v| v["error"]["code"] == -32600);
    assert_eq!(r["id"], 7, "{r}");
    // A request weft does not handle: an error response, not silence.
    let id = 99;
    c.send(json!({"jsonrpc": "2.0", "id": id, "method": "textDocument/formatting", "params": {}}));
    let r = c.wait("the formatting answer", |v| v["id"] == id);
    assert_eq!(r["error"]["code"], -32601, "{r}");
    // Questions about a document never opened, and malformed params: null answers.
    let r = c.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": "file:///nowhere.toml"}, "position": {"line": 0, "character": 0}}),
    );
    assert!(r.is_null());
    let r = c.request("textDocument/definition", json!({"nonsense": true}));
    assert!(r.is_null());
    // Documents that are no materials.
    let docs = [
        ("file:///tmp/weft-lsp-binary.toml", "\u{1}\u{2}[[[ garbage".to_string(), "E0005"),
        ("file:///tmp/weft-lsp-huge.toml", format!("[material]\nname = \"h\"\n{}", "# x\n".repeat(600_000)), "E0003"),
        (
            "untitled:Untitled-1",
            "[material]\nname = \"u\"\nextends = \"weft:standard\"\nqueue = \"soon\"\n".into(),
            "E0108",
        ),
    ];
    for (uri, text, code) in &docs {
        c.notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "toml", "version": 1, "text": text}}),
        );
        let diags = c.diagnostics_for(uri);
        assert_eq!(diags.first().map(|d| d["code"].clone()), Some(json!(code)), "{uri}: {diags:?}");
        let r = c.request(
            "textDocument/completion",
            json!({"textDocument": {"uri": uri}, "position": {"line": 1000000, "character": 1000000}}),
        );
        assert!(r.is_null() || r.is_array(), "{r}");
    }
    let r = c.request("shutdown", Value::Null);
    assert!(r.is_null());
    c.notify("exit", Value::Null);
    assert!(c.child.wait().expect("wait").success());
}
