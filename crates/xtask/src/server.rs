//! A small static file server for `dist/`, used by `cargo xtask serve` and by the e2e tests.
//!
//! It sends the same security headers the lesson must live with in production (a strict
//! Content-Security-Policy that still lets WebAssembly compile), so a page that only works
//! without them fails here first. One thread per connection keeps it simple; it only ever serves
//! one developer, one test run or the bench on loopback. Connections are kept alive between
//! requests, as any production server keeps them, so that the bench does not measure a new
//! connection for every file of a page.

use std::io::{self, BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

/// Sent with every response, errors included.
pub(crate) const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; \
     script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:; \
     object-src 'none'; base-uri 'none'";

/// Requests bigger than this are refused; ours are a request line and a few headers.
const MAX_HEAD_BYTES: usize = 16 * 1024;

/// How long a kept connection may wait for its next request.
const KEEP_ALIVE: Duration = Duration::from_secs(5);

/// Serves the files under `root` on `listener` until the process ends.
pub(crate) fn serve_dir(root: &Path, listener: TcpListener) -> io::Result<()> {
    let root = Arc::new(root.to_path_buf());
    for stream in listener.incoming() {
        let stream = match stream {
            Ok(stream) => stream,
            // A connection that died before we accepted it is not the server's problem.
            Err(error) => {
                eprintln!("serve: accept failed: {error}");
                continue;
            }
        };
        let root = Arc::clone(&root);
        std::thread::spawn(move || {
            if let Err(error) = handle(&root, stream) {
                // Browsers drop connections they no longer need; that is not worth a line.
                if !matches!(
                    error.kind(),
                    io::ErrorKind::BrokenPipe
                        | io::ErrorKind::ConnectionReset
                        | io::ErrorKind::WouldBlock
                        | io::ErrorKind::TimedOut
                        | io::ErrorKind::UnexpectedEof
                ) {
                    eprintln!("serve: {error}");
                }
            }
        });
    }
    Ok(())
}

/// What a request asks for, once its target has been checked.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Resolved {
    /// A file to send.
    File(PathBuf),
    /// A directory named without its trailing slash: send the browser to `location`, so that
    /// relative links inside its index page resolve against the directory.
    Redirect(String),
    /// Nothing there.
    NotFound,
    /// A target that tries to leave the root or cannot be decoded.
    Rejected,
}

/// Maps a request target (`/css/site.css?v=1`) to a file under `root`.
///
/// Rejects any `..` or `.` segment, backslashes and NUL bytes after percent-decoding, so that
/// no request can name a file outside `root`.
pub(crate) fn resolve(root: &Path, target: &str) -> Resolved {
    let path = target.split(['?', '#']).next().unwrap_or_default();
    if !path.starts_with('/') {
        return Resolved::Rejected;
    }
    let Some(decoded) = percent_decode(path) else {
        return Resolved::Rejected;
    };
    let mut file = root.to_path_buf();
    for segment in decoded.split('/').filter(|segment| !segment.is_empty()) {
        if segment == ".." || segment == "." || segment.contains(['\\', '\0']) {
            return Resolved::Rejected;
        }
        file.push(segment);
    }
    if file.is_dir() {
        if !decoded.ends_with('/') {
            return Resolved::Redirect(format!("{path}/"));
        }
        file.push("index.html");
    }
    if file.is_file() {
        Resolved::File(file)
    } else {
        Resolved::NotFound
    }
}

/// Decodes `%XX` escapes; `None` if an escape is malformed or the result is not UTF-8.
fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The Content-Type for a file, by extension. JavaScript must be a JavaScript type or module
/// scripts are refused under `nosniff`, and wasm must be `application/wasm` for streaming
/// compilation.
pub(crate) fn mime_type(path: &Path) -> &'static str {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default();
    match extension.to_ascii_lowercase().as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "ico" => "image/x-icon",
        "json" | "map" => "application/json",
        "md" => "text/markdown; charset=utf-8",
        "txt" => "text/plain; charset=utf-8",
        "woff2" => "font/woff2",
        _ => "application/octet-stream",
    }
}

struct Response {
    status: &'static str,
    content_type: &'static str,
    location: Option<String>,
    body: Vec<u8>,
}

fn handle(root: &Path, stream: TcpStream) -> io::Result<()> {
    // A client that opens a connection and never speaks must not pin a thread forever.
    stream.set_read_timeout(Some(Duration::from_secs(30)))?;
    // Each response goes out at once (see `write_response`).
    stream.set_nodelay(true)?;
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut writer = stream;
    while let Some(request) = read_head(&mut reader)? {
        let response = respond(root, &request.method, &request.target);
        if !response.status.starts_with('2') && !response.status.starts_with('3') {
            eprintln!(
                "serve: {} {} -> {}",
                request.method, request.target, response.status
            );
        }
        write_response(
            &mut writer,
            &response,
            request.method == "HEAD",
            request.keep_alive,
        )?;
        if !request.keep_alive {
            break;
        }
        // An idle kept connection holds a thread; browsers open another cheaply, so it is let
        // go after the time the response's `Keep-Alive` header promised.
        writer.set_read_timeout(Some(KEEP_ALIVE))?;
    }
    Ok(())
}

/// One request's line, and whether the client will send another on its connection.
#[derive(Debug, PartialEq, Eq)]
struct Request {
    method: String,
    target: String,
    keep_alive: bool,
}

/// Reads the request line and the headers, keeping only whether the connection stays open;
/// `None` if the client closed first. It stays open as HTTP/1.1 has it by default, unless the
/// client's `Connection` header lists `close`; for HTTP/1.0 only if it lists `keep-alive`. A
/// request that may carry a body (any method but GET and HEAD, or a `Content-Length` or
/// `Transfer-Encoding` header) closes it: the body is never read, and would be taken for the
/// next request.
fn read_head(reader: &mut impl BufRead) -> io::Result<Option<Request>> {
    let mut request_line = String::new();
    if reader.read_line(&mut request_line)? == 0 {
        return Ok(None);
    }
    let mut parts = request_line.split_whitespace();
    let method = parts.next().unwrap_or_default().to_string();
    let target = parts.next().unwrap_or_default().to_string();
    let http_1_1 = parts.next() == Some("HTTP/1.1");
    let (mut close_listed, mut keep_alive_listed) = (false, false);
    let mut body = method != "GET" && method != "HEAD";
    let mut total = request_line.len();
    loop {
        let mut line = String::new();
        let read = reader.read_line(&mut line)?;
        total += read;
        if total > MAX_HEAD_BYTES {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                "request head too large",
            ));
        }
        if read == 0 || line == "\r\n" || line == "\n" {
            break;
        }
        let Some((name, value)) = line.split_once(':') else {
            continue;
        };
        let name = name.trim();
        if name.eq_ignore_ascii_case("connection") {
            for token in value.split(',').map(str::trim) {
                close_listed |= token.eq_ignore_ascii_case("close");
                keep_alive_listed |= token.eq_ignore_ascii_case("keep-alive");
            }
        } else if name.eq_ignore_ascii_case("transfer-encoding")
            || (name.eq_ignore_ascii_case("content-length") && value.trim() != "0")
        {
            body = true;
        }
    }
    let keep_alive = !body && !close_listed && (http_1_1 || keep_alive_listed);
    Ok(Some(Request {
        method,
        target,
        keep_alive,
    }))
}

fn respond(root: &Path, method: &str, target: &str) -> Response {
    if method != "GET" && method != "HEAD" {
        return text_response("405 Method Not Allowed", "Only GET and HEAD are served.");
    }
    match resolve(root, target) {
        Resolved::File(file) => match std::fs::read(&file) {
            Ok(body) => Response {
                status: "200 OK",
                content_type: mime_type(&file),
                location: None,
                body,
            },
            Err(error) => {
                eprintln!("serve: reading {}: {error}", file.display());
                text_response("500 Internal Server Error", "The file could not be read.")
            }
        },
        Resolved::Redirect(location) => Response {
            status: "301 Moved Permanently",
            content_type: "text/plain; charset=utf-8",
            location: Some(location),
            body: Vec::new(),
        },
        Resolved::NotFound => not_found(root),
        Resolved::Rejected => text_response("400 Bad Request", "That path is not served."),
    }
}

/// The site's own `404.html` if it has one, else a minimal page.
fn not_found(root: &Path) -> Response {
    let body = std::fs::read(root.join("404.html")).unwrap_or_else(|_| {
        b"<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
          <title>Not found</title></head>\n<body><h1>Not found</h1>\
          <p>There is no page at this address. <a href=\"/\">Go to the lesson</a>.</p>\
          </body></html>\n"
            .to_vec()
    });
    Response {
        status: "404 Not Found",
        content_type: "text/html; charset=utf-8",
        location: None,
        body,
    }
}

fn text_response(status: &'static str, text: &str) -> Response {
    Response {
        status,
        content_type: "text/plain; charset=utf-8",
        location: None,
        body: format!("{text}\n").into_bytes(),
    }
}

fn write_response(
    stream: &mut TcpStream,
    response: &Response,
    head_only: bool,
    keep_alive: bool,
) -> io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n\
         Content-Security-Policy: {CONTENT_SECURITY_POLICY}\r\n\
         X-Content-Type-Options: nosniff\r\n\
         Cache-Control: no-cache\r\n",
        response.status,
        response.content_type,
        response.body.len(),
    );
    if keep_alive {
        head.push_str(&format!(
            "Connection: keep-alive\r\nKeep-Alive: timeout={}\r\n",
            KEEP_ALIVE.as_secs()
        ));
    } else {
        head.push_str("Connection: close\r\n");
    }
    if let Some(location) = &response.location {
        head.push_str(&format!("Location: {location}\r\n"));
    }
    head.push_str("\r\n");
    // One write, on a socket without Nagle's algorithm (see `handle`): the body never waits
    // behind a small head for the client's acknowledgement.
    let mut message = head.into_bytes();
    if !head_only {
        message.extend_from_slice(&response.body);
    }
    stream.write_all(&message)?;
    stream.flush()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    /// A tiny site in a scratch directory, removed when dropped.
    struct Site(PathBuf);

    impl Site {
        fn new(name: &str) -> Self {
            let dir =
                std::env::temp_dir().join(format!("xtask-server-{name}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(dir.join("root/css")).unwrap();
            std::fs::create_dir_all(dir.join("root/docs")).unwrap();
            std::fs::write(dir.join("root/index.html"), "<title>home</title>").unwrap();
            std::fs::write(dir.join("root/css/site.css"), "body{}").unwrap();
            std::fs::write(dir.join("root/docs/index.html"), "docs").unwrap();
            std::fs::write(dir.join("secret.txt"), "outside").unwrap();
            Self(dir)
        }

        /// Serves the site on a loopback port, for the rest of the test run.
        fn serve(&self) -> std::net::SocketAddr {
            let listener = TcpListener::bind("127.0.0.1:0").unwrap();
            let address = listener.local_addr().unwrap();
            let root = self.root();
            std::thread::spawn(move || serve_dir(&root, listener));
            address
        }

        fn root(&self) -> PathBuf {
            self.0.join("root")
        }
    }

    impl Drop for Site {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn traversal_is_rejected() {
        let site = Site::new("traversal");
        let root = site.root();
        for target in [
            "/../secret.txt",
            "/css/../../secret.txt",
            "/%2e%2e/secret.txt",
            "/%2E%2E%2Fsecret.txt",
            "/css/%2e%2e/index.html",
            "/./index.html",
            "/..%5csecret.txt",
            "/index.html%00",
            "/%zz",
            "relative/index.html",
            "http://example.invalid/",
        ] {
            assert_eq!(resolve(&root, target), Resolved::Rejected, "{target}");
        }
    }

    #[test]
    fn files_resolve_under_the_root() {
        let site = Site::new("files");
        let root = site.root();
        assert_eq!(resolve(&root, "/"), Resolved::File(root.join("index.html")));
        assert_eq!(
            resolve(&root, "/index.html"),
            Resolved::File(root.join("index.html"))
        );
        assert_eq!(
            resolve(&root, "/css/site.css?v=3#x"),
            Resolved::File(root.join("css/site.css"))
        );
        assert_eq!(
            resolve(&root, "//css//site.css"),
            Resolved::File(root.join("css/site.css"))
        );
        assert_eq!(
            resolve(&root, "/docs/"),
            Resolved::File(root.join("docs/index.html"))
        );
        assert_eq!(
            resolve(&root, "/docs?a=b"),
            Resolved::Redirect("/docs/".into())
        );
        assert_eq!(resolve(&root, "/missing.js"), Resolved::NotFound);
        assert_eq!(resolve(&root, "/css/"), Resolved::NotFound);
    }

    #[test]
    fn mime_types_match_what_browsers_require() {
        let cases = [
            ("index.html", "text/html; charset=utf-8"),
            ("pkg/jacobian_arm.js", "text/javascript; charset=utf-8"),
            ("css/site.css", "text/css; charset=utf-8"),
            ("pkg/jacobian_arm_bg.wasm", "application/wasm"),
            ("img/arm.svg", "image/svg+xml"),
            ("img/arm.PNG", "image/png"),
            ("data.json", "application/json"),
            ("README.md", "text/markdown; charset=utf-8"),
            ("no-extension", "application/octet-stream"),
        ];
        for (path, expected) in cases {
            assert_eq!(mime_type(Path::new(path)), expected, "{path}");
        }
    }

    #[test]
    fn responses_carry_security_headers() {
        let site = Site::new("headers");
        let address = site.serve();
        for (target, status) in [("/", "200 OK"), ("/nope", "404 Not Found")] {
            let mut stream = TcpStream::connect(address).unwrap();
            write!(
                stream,
                "GET {target} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"
            )
            .unwrap();
            let mut reply = String::new();
            stream.read_to_string(&mut reply).unwrap();
            assert!(
                reply.starts_with(&format!("HTTP/1.1 {status}\r\n")),
                "{reply}"
            );
            assert!(reply.contains(&format!(
                "Content-Security-Policy: {CONTENT_SECURITY_POLICY}\r\n"
            )));
            assert!(
                reply.contains("X-Content-Type-Options: nosniff\r\n"),
                "{reply}"
            );
        }
    }

    #[test]
    fn a_connection_is_kept_only_where_http_allows_and_no_body_can_follow() {
        let kept = |head: &str| {
            read_head(&mut head.as_bytes())
                .unwrap()
                .map(|request| request.keep_alive)
        };
        assert_eq!(kept("GET / HTTP/1.1\r\nHost: x\r\n\r\n"), Some(true));
        assert_eq!(
            kept("GET / HTTP/1.1\r\nConnection: TE, Close\r\n\r\n"),
            Some(false)
        );
        assert_eq!(kept("GET / HTTP/1.0\r\n\r\n"), Some(false));
        assert_eq!(
            kept("GET / HTTP/1.0\r\nConnection: Keep-Alive\r\n\r\n"),
            Some(true)
        );
        assert_eq!(
            kept("GET / HTTP/1.1\r\nContent-Length: 0\r\n\r\n"),
            Some(true)
        );
        assert_eq!(
            kept("GET / HTTP/1.1\r\nContent-Length: 3\r\n\r\nabc"),
            Some(false)
        );
        assert_eq!(
            kept("GET / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n"),
            Some(false)
        );
        assert_eq!(kept("POST / HTTP/1.1\r\n\r\n"), Some(false));
        assert_eq!(kept(""), None);
    }

    #[test]
    fn a_connection_serves_requests_until_the_client_says_close() {
        let site = Site::new("keep-alive");
        let address = site.serve();
        let mut stream = TcpStream::connect(address).unwrap();
        stream
            .set_read_timeout(Some(Duration::from_secs(10)))
            .unwrap();
        write!(
            stream,
            "GET /css/site.css HTTP/1.1\r\nHost: x\r\n\r\n\
             GET / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        // Ends only if the server closes the connection after the second response.
        let mut reply = String::new();
        stream.read_to_string(&mut reply).unwrap();
        let starts: Vec<usize> = reply
            .match_indices("HTTP/1.1 200 OK\r\n")
            .map(|(at, _)| at)
            .collect();
        assert_eq!(starts.len(), 2, "{reply}");
        let (first, second) = reply.split_at(starts[1]);
        assert!(first.contains("Connection: keep-alive\r\n"), "{first}");
        assert!(first.ends_with("\r\n\r\nbody{}"), "{first}");
        assert!(second.contains("Connection: close\r\n"), "{second}");
        assert!(second.ends_with("<title>home</title>"), "{second}");
    }
}
