//! candela in a headless Chromium-family browser's WebGPU (Tint compiles the WGSL, Dawn runs
//! it, on whatever adapter the browser has: SwiftShader where there is no GPU).
//!
//! [`Browser::sweep`] is `candela verify` there: every case's kernel, composed and compacted to
//! WGSL text, run by a page of its own, each result judged against the twin within the same
//! bound as [`crate::verify::run_case`]'s. [`Browser::capture`] opens a page of your own (the
//! lecture's web page) and returns the pixels it posts back.
//!
//! [`Browser::drive`] opens a page of the caller's own and gives a [`Driver`] that sends it
//! messages and waits for its replies, one at a time: the benchmark's kernels run that way.
//!
//! The sweep's page talks to a server of this process bound to 127.0.0.1 only: it fetches the
//! tasks (the kernel text, the bindings' bytes, the inputs) and posts back the adapter it was
//! given and each kernel's raw results, or the compiler's or the device's error. The inputs are
//! the wgpu sweep's ([`crate::verify::run_with`]) for the same seed, so a browser's table and a
//! wgpu adapter's are of the same elements. The browser runs in a profile folder of its own,
//! removed with it when the sweep ends, fails or runs out of time.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use crate::Error;
use crate::gpu::{Call, MAX_GROUPS_PER_DIM, WORKGROUP};
use crate::variant::NumericRange;
use crate::verify::{Case, Report, inputs, judge, on_path};

/// The page: plain WebGPU, no framework; [`with_adapter_js`] completes it.
const PAGE: &str = include_str!("browser/verify.html");

/// The JavaScript function `candelaAdapter()` that candela's pages request their adapter with:
/// it resolves to `{ adapter, info, name }`, `name` as [`BrowserRun::adapter`] gives it (`vendor
/// / architecture`, the description where there is one, and the browser's version). A page
/// marks where it goes with the comment `/* candela::browser::ADAPTER_JS */`, which
/// [`with_adapter_js`] replaces.
pub const ADAPTER_JS: &str = include_str!("browser/adapter.js");

/// `page` with its `/* candela::browser::ADAPTER_JS */` comment replaced by [`ADAPTER_JS`].
pub fn with_adapter_js(page: &str) -> String {
    page.replace("/* candela::browser::ADAPTER_JS */", ADAPTER_JS)
}

/// The names the browser is looked for under, in this order, after `CANDELA_BROWSER`.
pub const BROWSER_NAMES: [&str; 4] = [
    "chromium",
    "chromium-browser",
    "google-chrome",
    "google-chrome-stable",
];

/// A Chromium-family browser to run the sweep in.
#[derive(Clone, Debug)]
pub struct Browser {
    /// The program.
    pub program: PathBuf,
    /// How long the whole sweep may take before the browser is stopped and the sweep fails.
    pub timeout: Duration,
}

/// A browser's sweep: the adapter its page was given, and one report per case and path.
#[derive(Clone, Debug)]
pub struct BrowserRun {
    /// The adapter as the page reports it (`vendor / architecture`, the description where there
    /// is one) and the browser's version, e.g. `google / swiftshader (WebGPU in Chrome 156)`.
    pub adapter: String,
    /// The reports, in the order of the cases, as [`crate::verify::run_case`] gives them.
    pub reports: Vec<Report>,
}

/// One kernel the page runs: a case on a numeric path. Its inputs are made when the page asks
/// for them and dropped once its results are judged, so that a sweep of a million samples a
/// function holds one function's elements at a time.
struct Task {
    case: usize,
    range: Option<NumericRange>,
    call: Call,
    wgsl: String,
    samples: usize,
    seed: u64,
    edges: usize,
    inputs: Option<Vec<f32>>,
    outputs: Option<Vec<f32>>,
}

impl Task {
    fn elements(&self) -> usize {
        self.samples + self.edges
    }

    fn path(&self) -> NumericRange {
        self.range.unwrap_or(NumericRange::Ordinary)
    }
}

impl Browser {
    /// The browser named by `CANDELA_BROWSER`, or the first of [`BROWSER_NAMES`] on the `PATH`;
    /// `None` where there is none. The timeout is 30 minutes.
    pub fn find() -> Option<Browser> {
        let program = std::env::var_os("CANDELA_BROWSER")
            .map(PathBuf::from)
            .or_else(|| BROWSER_NAMES.iter().find_map(|name| find_program(name)))?;
        Some(Browser {
            program,
            timeout: Duration::from_secs(30 * 60),
        })
    }

    /// The same browser with another time limit for the whole sweep.
    pub fn with_timeout(mut self, timeout: Duration) -> Browser {
        self.timeout = timeout;
        self
    }

    /// Runs `cases` in the browser: `samples` random elements each (seeded by
    /// [`Case::seed`] of `seed`) and its edge and stress cases, on each numeric path where the
    /// paths compose to different code. `progress` is called with each report as it is judged.
    pub fn sweep(
        &self,
        cases: &[Case],
        samples: usize,
        seed: u64,
        mut progress: impl FnMut(&Report),
    ) -> Result<BrowserRun, Error> {
        let mut tasks = tasks(cases, samples, seed)?;
        let count = tasks.len();
        let mut adapter = None;
        // Read by the timeout's message while the handler counts.
        let done = std::cell::Cell::new(0);
        let mut reports: Vec<Option<Vec<Report>>> = vec![None; cases.len()];
        self.session(
            "/",
            |url, body| {
                let answer = route(url, body, cases, &mut tasks, &mut adapter)?;
                // Judge every task that has reported and not been judged yet.
                for task in &mut tasks {
                    if task.outputs.is_none() {
                        continue;
                    }
                    if let (Some(outputs), Some(inputs)) = (task.outputs.take(), task.inputs.take())
                    {
                        let case = &cases[task.case];
                        let mut report = judge(case, task.path(), &inputs, &outputs, task.edges);
                        report.range = task.range;
                        progress(&report);
                        reports[task.case].get_or_insert_with(Vec::new).push(report);
                        done.set(done.get() + 1);
                    }
                }
                Ok((answer, done.get() == count))
            },
            || format!("{} of {count} kernels reported", done.get()),
        )?;
        let adapter = adapter.unwrap_or_else(|| "an adapter the page did not name".into());
        Ok(BrowserRun {
            adapter,
            reports: reports.into_iter().flatten().flatten().collect(),
        })
    }

    /// Opens `page` (a path with its query, such as `/index.html?capture`) of the folder `root`,
    /// served from 127.0.0.1, and returns what the page posts to `/capture` (its query and its
    /// body: the pixels the lecture's page reads back from its canvas). A post to
    /// `/capture-failed` is the page's error. Files are served from `root` only, by their
    /// names (letters, digits, `_`, `-` and `.`, in folders of such names).
    pub fn capture(&self, root: &Path, page: &str) -> Result<Capture, Error> {
        let mut captured = None;
        self.session(
            page,
            |url, body| {
                let (path, query) = url.split_once('?').unwrap_or((url, ""));
                match path {
                    "/capture" => {
                        captured = Some(Capture {
                            query: query.to_string(),
                            body: body.to_vec(),
                        });
                        Ok((Answer::Ack, true))
                    }
                    "/capture-failed" => Err(Error::Browser(format!(
                        "{page}: {}",
                        String::from_utf8_lossy(body)
                    ))),
                    _ => Ok((serve_file(root, path)?, false)),
                }
            },
            || format!("{page} posted nothing to /capture"),
        )?;
        captured.ok_or_else(|| Error::Browser(format!("{page} posted nothing")))
    }

    /// Opens `page` (an HTML document) in the browser and returns the [`Driver`] that talks to
    /// it. The page asks `GET /next` for each message: 4 bytes of little-endian length, that
    /// many bytes of JSON text, then the message's binary payload; `{"op":"wait"}` where none
    /// came within 20 s (ask again), and `{"op":"done"}` once the driver is closed. It answers
    /// each message once, `POST /reply` with the result's bytes or `POST /reply-error` with why
    /// there is none; `POST /fail` ends the session with the page's error.
    pub fn drive(&self, page: String) -> Result<Driver, Error> {
        let (to_page, messages) = mpsc::channel::<Vec<u8>>();
        let (replies, from_page) = mpsc::channel::<Result<Vec<u8>, String>>();
        let browser = self.clone();
        let session = std::thread::spawn(move || {
            browser.session(
                "/",
                |url, body| match url {
                    "/" => Ok((Answer::Bytes(page.as_bytes().to_vec(), "text/html"), false)),
                    "/next" => match messages.recv_timeout(Duration::from_secs(20)) {
                        Ok(message) => {
                            Ok((Answer::Bytes(message, "application/octet-stream"), false))
                        }
                        Err(mpsc::RecvTimeoutError::Timeout) => Ok((
                            Answer::Bytes(
                                framed(r#"{"op":"wait"}"#, &[]),
                                "application/octet-stream",
                            ),
                            false,
                        )),
                        Err(mpsc::RecvTimeoutError::Disconnected) => Ok((
                            Answer::Bytes(
                                framed(r#"{"op":"done"}"#, &[]),
                                "application/octet-stream",
                            ),
                            true,
                        )),
                    },
                    "/reply" => {
                        // A driver that stopped waiting has gone; the session ends at the next
                        // `/next`.
                        let _ = replies.send(Ok(body.to_vec()));
                        Ok((Answer::Ack, false))
                    }
                    "/reply-error" => {
                        let _ = replies.send(Err(String::from_utf8_lossy(body).into_owned()));
                        Ok((Answer::Ack, false))
                    }
                    "/fail" => Err(Error::Browser(format!(
                        "the page failed: {}",
                        String::from_utf8_lossy(body)
                    ))),
                    "/favicon.ico" => Ok((Answer::Bytes(Vec::new(), "image/x-icon"), false)),
                    _ => Err(Error::Browser(format!("the page asked for `{url}`"))),
                },
                || "the page did not answer".to_string(),
            )
        });
        Ok(Driver {
            to_page: Some(to_page),
            from_page,
            session: Some(session),
        })
    }

    /// Starts the browser on `page` of a server bound to 127.0.0.1 and answers its requests with
    /// `handle` (the URL and the body, giving the answer and whether the session is over) until
    /// it is over, the browser exits or the time runs out (`pending` says what was missing).
    /// The browser and its profile are gone when this returns.
    fn session(
        &self,
        page: &str,
        mut handle: impl FnMut(&str, &[u8]) -> Result<(Answer, bool), Error>,
        pending: impl Fn() -> String,
    ) -> Result<(), Error> {
        let server = tiny_http::Server::http("127.0.0.1:0")
            .map_err(|e| Error::Browser(format!("cannot listen on 127.0.0.1: {e}")))?;
        let port = server
            .server_addr()
            .to_ip()
            .map(|a| a.port())
            .ok_or_else(|| Error::Browser("the server has no IP address".into()))?;
        let profile = Profile::new()?;
        let url = format!("http://127.0.0.1:{port}{page}");
        let mut browser = Running::start(&self.program, &profile, &url)?;
        let deadline = Instant::now() + self.timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(Error::Browser(format!(
                    "{} before the {:.0} s limit",
                    pending(),
                    self.timeout.as_secs_f64()
                )));
            }
            if let Some(status) = browser.exited() {
                return Err(Error::Browser(format!(
                    "the browser exited ({status}); {}:\n{}",
                    pending(),
                    profile.log_tail()
                )));
            }
            let Some(mut request) = server
                .recv_timeout(left.min(Duration::from_millis(500)))
                .map_err(|e| Error::Browser(format!("the server failed: {e}")))?
            else {
                continue;
            };
            let url = request.url().to_string();
            let mut body = Vec::new();
            request
                .as_reader()
                .read_to_end(&mut body)
                .map_err(|e| Error::Browser(format!("reading {url}: {e}")))?;
            let answer = handle(&url, &body);
            let response = match &answer {
                Ok((Answer::Bytes(bytes, kind), _)) => respond(bytes.clone(), kind),
                Ok((Answer::Ack, _)) => respond(Vec::new(), "text/plain"),
                Err(e) => respond(e.to_string().into_bytes(), "text/plain").with_status_code(500),
            };
            // The page may be gone already; the answer is what counts.
            let _ = request.respond(response);
            if answer?.1 {
                browser.stop();
                return Ok(());
            }
        }
    }
}

/// What a page posted to `/capture`: the query of its URL and its body.
#[derive(Clone, Debug)]
pub struct Capture {
    /// The query after `?`, as the page wrote it.
    pub query: String,
    /// The bytes.
    pub body: Vec<u8>,
}

impl Capture {
    /// The value of `name` in the query, `%`-decoded.
    pub fn param(&self, name: &str) -> Option<String> {
        self.query.split('&').find_map(|pair| {
            let (key, value) = pair.split_once('=')?;
            (key == name).then(|| percent_decode(value))
        })
    }
}

/// A page opened by [`Browser::drive`]: [`Driver::call`] sends it a message and waits for its
/// reply. Closing or dropping the driver ends the session and stops the browser.
pub struct Driver {
    to_page: Option<mpsc::Sender<Vec<u8>>>,
    from_page: mpsc::Receiver<Result<Vec<u8>, String>>,
    session: Option<std::thread::JoinHandle<Result<(), Error>>>,
}

impl Driver {
    /// Sends `message` (JSON text) with `payload` and returns the page's reply: its bytes, or
    /// [`Error::Browser`] with the page's reason, or the session's error where it ended (the
    /// browser exited, the page failed, the time ran out).
    pub fn call(&mut self, message: &str, payload: &[u8]) -> Result<Vec<u8>, Error> {
        let sent = self
            .to_page
            .as_ref()
            .is_some_and(|to| to.send(framed(message, payload)).is_ok());
        let reply = if sent {
            self.from_page.recv().ok()
        } else {
            None
        };
        match reply {
            Some(Ok(bytes)) => Ok(bytes),
            Some(Err(why)) => Err(Error::Browser(why)),
            None => Err(self.ended()),
        }
    }

    /// Ends the session: the page is told it is done and the browser stopped. The session's
    /// error, if it had one.
    pub fn close(mut self) -> Result<(), Error> {
        self.to_page = None;
        match self.session.take().map(|s| s.join()) {
            Some(Ok(result)) => result,
            Some(Err(_)) => Err(Error::Browser("the browser's server panicked".into())),
            None => Ok(()),
        }
    }

    /// Why no reply came: the session's error, once it has ended.
    fn ended(&mut self) -> Error {
        self.to_page = None;
        match self.session.take().map(|s| s.join()) {
            Some(Ok(Err(e))) => e,
            Some(Err(_)) => Error::Browser("the browser's server panicked".into()),
            _ => Error::Browser("the page ended the session without a reply".into()),
        }
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        self.to_page = None;
        if let Some(session) = self.session.take() {
            let _ = session.join();
        }
    }
}

/// A message as the driven page reads it: the JSON's length (4 bytes, little-endian), the JSON,
/// the payload.
fn framed(message: &str, payload: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(4 + message.len() + payload.len());
    bytes.extend_from_slice(&(message.len() as u32).to_le_bytes());
    bytes.extend_from_slice(message.as_bytes());
    bytes.extend_from_slice(payload);
    bytes
}

fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match bytes[i] {
            b'%' if i + 2 < bytes.len() => match (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                (Some(h), Some(l)) => {
                    out.push((h * 16 + l) as u8);
                    i += 3;
                    continue;
                }
                _ => out.push(b'%'),
            },
            b'+' => out.push(b' '),
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The file at `path` under `root`, with its content type; an error for any other path.
fn serve_file(root: &Path, path: &str) -> Result<Answer, Error> {
    let path = if path == "/" { "/index.html" } else { path };
    let plain = |part: &str| {
        !part.is_empty()
            && part != "."
            && part != ".."
            && part
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c))
    };
    let parts: Vec<&str> = path.trim_start_matches('/').split('/').collect();
    if !parts.iter().all(|p| plain(p)) {
        return Err(Error::Browser(format!("the page asked for `{path}`")));
    }
    let file = parts.iter().fold(root.to_path_buf(), |dir, p| dir.join(p));
    let kind = match file.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("json") => "application/json",
        Some("png") => "image/png",
        _ => "text/plain; charset=utf-8",
    };
    if parts == ["favicon.ico"] {
        return Ok(Answer::Bytes(Vec::new(), "image/x-icon"));
    }
    let bytes = std::fs::read(&file).map_err(|source| Error::Io {
        path: file.display().to_string(),
        source,
    })?;
    Ok(Answer::Bytes(bytes, kind))
}

/// The tasks of `cases`: per case one kernel where both numeric paths compose to the same text,
/// else one per path, the ordinary one first.
fn tasks(cases: &[Case], samples: usize, seed: u64) -> Result<Vec<Task>, Error> {
    let mut shaders = crate::Shaders::new()?;
    let mut wgsl = |call: &Call| -> Result<String, Error> {
        let composed =
            shaders.compose("candela_kernel.wgsl", &call.kernel_source()?, &call.defs)?;
        Ok(crate::compact("candela_kernel.wgsl", composed)?.wgsl)
    };
    let mut tasks = Vec::new();
    for (index, case) in cases.iter().enumerate() {
        let texts = NumericRange::ALL
            .iter()
            .map(|&range| wgsl(&on_path(&case.call, range)))
            .collect::<Result<Vec<_>, _>>()?;
        let ranges: Vec<(Option<NumericRange>, &String)> = if texts[0] == texts[1] {
            vec![(None, &texts[0])]
        } else {
            NumericRange::ALL
                .iter()
                .map(|&r| Some(r))
                .zip(&texts)
                .collect()
        };
        for (range, text) in ranges {
            let path = range.unwrap_or(NumericRange::Ordinary);
            // The edge and stress elements alone, to count them.
            let (_, edges) = inputs(case, path, 0, case.seed(seed))?;
            tasks.push(Task {
                case: index,
                range,
                call: on_path(&case.call, path),
                wgsl: text.clone(),
                samples,
                seed: case.seed(seed),
                edges,
                inputs: None,
                outputs: None,
            });
        }
    }
    Ok(tasks)
}

/// What the server answers a request with.
enum Answer {
    Bytes(Vec<u8>, &'static str),
    Ack,
}

/// The server's routes: `GET /` the page, `GET /tasks` the kernels (JSON), `GET /input/N` and
/// `GET /binding/N/K` their bytes, `POST /adapter` the page's adapter, `POST /result/N` a
/// kernel's results (little-endian f32s), `POST /error/N` why it has none, `POST /fail` why
/// the page stopped.
fn route(
    url: &str,
    body: &[u8],
    cases: &[Case],
    tasks: &mut [Task],
    adapter: &mut Option<String>,
) -> Result<Answer, Error> {
    let parts: Vec<&str> = url.trim_start_matches('/').split('/').collect();
    let task = |n: &str, tasks: &[Task]| -> Result<usize, Error> {
        n.parse::<usize>()
            .ok()
            .filter(|&i| i < tasks.len())
            .ok_or_else(|| Error::Browser(format!("the page asked for task `{n}`, which is none")))
    };
    match parts.as_slice() {
        [""] => Ok(Answer::Bytes(
            with_adapter_js(PAGE).into_bytes(),
            "text/html",
        )),
        ["tasks"] => Ok(Answer::Bytes(
            manifest(tasks).into_bytes(),
            "application/json",
        )),
        ["input", n] => {
            let t = &mut tasks[task(n, tasks)?];
            let (made, _) = inputs(&cases[t.case], t.path(), t.samples, t.seed)?;
            let bytes = bytemuck::cast_slice(&made).to_vec();
            t.inputs = Some(made);
            Ok(Answer::Bytes(bytes, "application/octet-stream"))
        }
        ["binding", n, k] => {
            let i = task(n, tasks)?;
            let binding = k
                .parse::<usize>()
                .ok()
                .and_then(|k| tasks[i].call.bindings.get(k))
                .ok_or_else(|| Error::Browser(format!("task {i} has no binding `{k}`")))?;
            Ok(Answer::Bytes(
                binding.bytes.clone(),
                "application/octet-stream",
            ))
        }
        ["adapter"] => {
            *adapter = Some(String::from_utf8_lossy(body).trim().to_string());
            Ok(Answer::Ack)
        }
        ["result", n] => {
            let i = task(n, tasks)?;
            let t = &mut tasks[i];
            if t.inputs.is_none() {
                return Err(Error::Browser(format!(
                    "{}: the page sent results before it fetched the inputs",
                    t.call.function
                )));
            }
            let expected = t.elements() * t.call.ret.floats();
            if body.len() != 4 * expected {
                return Err(Error::Browser(format!(
                    "{}: the page sent {} bytes of results, not {}",
                    t.call.function,
                    body.len(),
                    4 * expected
                )));
            }
            t.outputs = Some(bytemuck::pod_collect_to_vec(body));
            Ok(Answer::Ack)
        }
        ["error", n] => {
            let i = task(n, tasks)?;
            Err(Error::Browser(format!(
                "{} ({}): {}",
                tasks[i].call.function,
                tasks[i].range.map_or("both paths", |r| r.label()),
                String::from_utf8_lossy(body)
            )))
        }
        ["fail"] => Err(Error::Browser(format!(
            "the page failed: {}",
            String::from_utf8_lossy(body)
        ))),
        ["favicon.ico"] => Ok(Answer::Bytes(Vec::new(), "image/x-icon")),
        _ => Err(Error::Browser(format!("the page asked for `{url}`"))),
    }
}

/// The kernels as the page reads them: per task its function, WGSL text, element sizes and
/// element count, and its bindings (group, binding, uniform or storage, size).
fn manifest(tasks: &[Task]) -> String {
    let list: Vec<serde_json::Value> = tasks
        .iter()
        .map(|t| {
            let bindings: Vec<serde_json::Value> = t
                .call
                .bindings
                .iter()
                .map(|b| {
                    serde_json::json!({
                        "group": b.group,
                        "binding": b.binding,
                        "uniform": b.uniform,
                    })
                })
                .collect();
            serde_json::json!({
                "function": t.call.function,
                "wgsl": t.wgsl,
                "inputFloats": t.call.input_floats(),
                "outputFloats": t.call.ret.floats(),
                "elements": t.elements(),
                "bindings": bindings,
            })
        })
        .collect();
    serde_json::json!({
        "workgroup": WORKGROUP,
        "maxGroupsPerDim": MAX_GROUPS_PER_DIM,
        "tasks": list,
    })
    .to_string()
}

fn respond(bytes: Vec<u8>, kind: &str) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    let response = tiny_http::Response::from_data(bytes);
    // Every kind here is a plain ASCII value; were one not, the browser would sniff the body.
    match tiny_http::Header::from_bytes("Content-Type", kind) {
        Ok(header) => response.with_header(header),
        Err(()) => response,
    }
}

/// `name` on the `PATH`, if it is there.
fn find_program(name: &str) -> Option<PathBuf> {
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|dir| dir.join(name))
        .find(|p| p.is_file())
}

/// The browser's own profile folder, removed when dropped; its log is kept inside it.
struct Profile(PathBuf);

impl Profile {
    fn new() -> Result<Profile, Error> {
        // Sessions of one process (tests on threads) each take the next number; create_dir
        // refuses a folder another process left.
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!(
            "candela-browser-{}-{n}-{nanos}",
            std::process::id()
        ));
        std::fs::create_dir(&dir).map_err(|source| Error::Write {
            path: dir.display().to_string(),
            source,
        })?;
        Ok(Profile(dir))
    }

    fn log(&self) -> PathBuf {
        self.0.join("candela-browser.log")
    }

    /// The last lines the browser wrote, for an error.
    fn log_tail(&self) -> String {
        let text = std::fs::read_to_string(self.log()).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(20)..].join("\n")
    }
}

impl Drop for Profile {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The browser process, stopped when dropped.
struct Running(Child);

impl Running {
    fn start(program: &Path, profile: &Profile, url: &str) -> Result<Running, Error> {
        let log = std::fs::File::create(profile.log()).map_err(|source| Error::Write {
            path: profile.log().display().to_string(),
            source,
        })?;
        let err = log.try_clone().map_err(|source| Error::Write {
            path: profile.log().display().to_string(),
            source,
        })?;
        use std::os::unix::process::CommandExt as _;
        let child = Command::new(program)
            // Its own process group, so that stopping it stops its renderer and GPU processes.
            .process_group(0)
            .args([
                "--headless=new",
                "--no-sandbox",
                "--enable-unsafe-webgpu",
                // Timestamps to the nanosecond, not to Chrome's 100 µs: the benchmark's samples
                // last a few milliseconds.
                "--disable-dawn-features=timestamp_quantization",
                "--no-first-run",
                "--no-default-browser-check",
                "--disable-extensions",
                "--disable-background-networking",
            ])
            .arg(format!("--user-data-dir={}", profile.0.display()))
            .arg(url)
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(err)
            .spawn()
            .map_err(|e| Error::Browser(format!("cannot start {}: {e}", program.display())))?;
        Ok(Running(child))
    }

    fn exited(&mut self) -> Option<std::process::ExitStatus> {
        self.0.try_wait().ok().flatten()
    }

    fn stop(&mut self) {
        if self.exited().is_some() {
            return;
        }
        let group = format!("-{}", self.0.id());
        let killed = Command::new("kill")
            .args(["-KILL", "--", &group])
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !killed {
            let _ = self.0.kill();
        }
        let _ = self.0.wait();
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.stop();
    }
}
