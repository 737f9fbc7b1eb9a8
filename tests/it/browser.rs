//! End-to-end test of the report's weight sliders: a headless Chromium driven through
//! WebDriver (`chromedriver`, Debian's chromium-driver) opens the report.html that
//! `stickslip report` writes for each scoring method (weighted sum, weighted product,
//! TOPSIS), moves weight sliders with key presses as a user does, and checks the page's
//! live weights, scores, ranks and recommendation against
//! `stickslip score --method … --weight … --json` with the weights the page shows.
//!
//! Needs `chromium` and `chromedriver` (found on PATH, or through `$STICKSLIP_CHROMIUM` and
//! `$STICKSLIP_CHROMEDRIVER`), so it is `#[ignore]`d; `.ci/run` installs both and runs
//! `cargo test -- --ignored`. The WebDriver client is a few lines of HTTP/1.1 over
//! `std::net::TcpStream`: the W3C protocol is JSON requests and responses, nothing more.

use std::io::{Read, Write};
use std::net::{Ipv4Addr, TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{json, Value};

use crate::util::{output as stickslip, scratch};

/// The W3C name of the key that holds an element reference in WebDriver JSON.
const ELEMENT_KEY: &str = "element-6066-11e4-a52e-4f735466cecf";
/// WebDriver key codes (W3C WebDriver, "Keyboard actions").
const HOME: &str = "\u{E011}";
const ARROW_LEFT: &str = "\u{E012}";
const ARROW_RIGHT: &str = "\u{E014}";

/// One HTTP/1.1 request to the driver on localhost; returns the status and the JSON body.
fn http(
    port: u16,
    method: &str,
    path: &str,
    body: Option<&Value>,
) -> std::io::Result<(u16, Value)> {
    let mut stream = TcpStream::connect((Ipv4Addr::LOCALHOST, port))?;
    stream.set_read_timeout(Some(Duration::from_secs(60)))?;
    let payload = body.map(|b| b.to_string()).unwrap_or_default();
    let mut request = format!(
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\nAccept: application/json\r\n"
    );
    if body.is_some() {
        request.push_str("Content-Type: application/json; charset=utf-8\r\n");
    }
    request.push_str(&format!("Content-Length: {}\r\n\r\n", payload.len()));
    stream.write_all(request.as_bytes())?;
    stream.write_all(payload.as_bytes())?;
    // chromedriver answers `Connection: close` in kind but keeps the socket open, so read
    // the head, then exactly Content-Length bytes (or a chunked body up to its last chunk)
    let invalid =
        |what: &str| std::io::Error::new(std::io::ErrorKind::InvalidData, what.to_string());
    let mut raw = Vec::new();
    let mut buffer = [0u8; 8192];
    let mut read_more = |raw: &mut Vec<u8>| -> std::io::Result<bool> {
        let n = stream.read(&mut buffer)?;
        raw.extend_from_slice(&buffer[..n]);
        Ok(n > 0)
    };
    let split = loop {
        if let Some(i) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            break i;
        }
        if !read_more(&mut raw)? {
            return Err(invalid("connection closed inside the response head"));
        }
    };
    let head = String::from_utf8_lossy(&raw[..split]).to_string();
    let status: u16 = head
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| invalid(&format!("bad status line in {head:?}")))?;
    let header = |name: &str| {
        head.lines().skip(1).find_map(|l| {
            let (k, v) = l.split_once(':')?;
            k.trim()
                .eq_ignore_ascii_case(name)
                .then(|| v.trim().to_string())
        })
    };
    let body_start = split + 4;
    let content = if header("transfer-encoding").is_some_and(|v| v.eq_ignore_ascii_case("chunked"))
    {
        loop {
            if let Some(body) = dechunk(&raw[body_start..]) {
                break body;
            }
            if !read_more(&mut raw)? {
                return Err(invalid("connection closed inside a chunked body"));
            }
        }
    } else if let Some(n) = header("content-length").and_then(|v| v.parse::<usize>().ok()) {
        while raw.len() < body_start + n {
            if !read_more(&mut raw)? {
                return Err(invalid("connection closed inside the body"));
            }
        }
        raw[body_start..body_start + n].to_vec()
    } else {
        while read_more(&mut raw)? {}
        raw[body_start..].to_vec()
    };
    let value = if content.is_empty() {
        Value::Null
    } else {
        serde_json::from_slice(&content).map_err(|e| invalid(&format!("{e}: {head}")))?
    };
    Ok((status, value))
}

/// A chunked HTTP body, joined.
fn dechunk(mut body: &[u8]) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    loop {
        let line_end = body.windows(2).position(|w| w == b"\r\n")?;
        let size_text = String::from_utf8_lossy(&body[..line_end]).to_string();
        let size = usize::from_str_radix(size_text.split(';').next()?.trim(), 16).ok()?;
        body = &body[line_end + 2..];
        if size == 0 {
            return Some(out);
        }
        out.extend_from_slice(body.get(..size)?);
        body = body.get(size + 2..)?;
    }
}

/// A program named by an environment variable, or found on PATH.
fn program(variable: &str, name: &str) -> PathBuf {
    if let Some(p) = std::env::var_os(variable) {
        return PathBuf::from(p);
    }
    std::env::var_os("PATH")
        .and_then(|path| {
            std::env::split_paths(&path)
                .map(|d| d.join(name))
                .find(|p| p.is_file())
        })
        .unwrap_or_else(|| {
            panic!("{name} not found on PATH and ${variable} unset (Debian: apt-get install chromium chromium-driver)")
        })
}

/// A running chromedriver with one browser session. Dropping it deletes the session and
/// kills the driver, also when an assertion fails halfway through the test.
struct Browser {
    driver: Child,
    port: u16,
    session: Option<String>,
    profile: PathBuf,
}

impl Browser {
    fn start(profile: PathBuf) -> Browser {
        let chromium = program("STICKSLIP_CHROMIUM", "chromium");
        let chromedriver = program("STICKSLIP_CHROMEDRIVER", "chromedriver");
        // a free port: the OS picks one, we release it and hand it to the driver
        let port = TcpListener::bind((Ipv4Addr::LOCALHOST, 0))
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .expect("a free localhost port");
        let driver = Command::new(&chromedriver)
            .arg(format!("--port={port}"))
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("starting {}: {e}", chromedriver.display()));
        let mut browser = Browser {
            driver,
            port,
            session: None,
            profile,
        };
        let started = Instant::now();
        loop {
            if let Ok((200, v)) = http(port, "GET", "/status", None) {
                if v["value"]["ready"] == json!(true) {
                    break;
                }
            }
            if let Ok(Some(status)) = browser.driver.try_wait() {
                panic!("chromedriver exited with {status} before it was ready");
            }
            assert!(
                started.elapsed() < Duration::from_secs(30),
                "chromedriver not ready after 30 s"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let args = [
            "--headless=new".to_string(),
            "--no-sandbox".to_string(),
            "--disable-gpu".to_string(),
            "--disable-background-networking".to_string(),
            "--disable-component-update".to_string(),
            "--disable-sync".to_string(),
            "--no-first-run".to_string(),
            "--window-size=1280,1024".to_string(),
            format!("--user-data-dir={}", browser.profile.display()),
        ];
        let capabilities = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium.to_string_lossy(), "args": args},
        }}});
        let session = browser.call("POST", "/session", Some(&capabilities));
        browser.session = Some(
            session["sessionId"]
                .as_str()
                .unwrap_or_else(|| panic!("no sessionId in {session}"))
                .to_string(),
        );
        browser
    }

    /// A WebDriver command; returns its `value`, panics with the driver's error.
    fn call(&self, method: &str, path: &str, body: Option<&Value>) -> Value {
        let (status, mut v) =
            http(self.port, method, path, body).unwrap_or_else(|e| panic!("{method} {path}: {e}"));
        assert_eq!(status, 200, "{method} {path}: {v}");
        v["value"].take()
    }

    fn session_path(&self, rest: &str) -> String {
        format!("/session/{}{rest}", self.session.as_deref().unwrap_or(""))
    }

    fn navigate(&self, url: &str) {
        self.call(
            "POST",
            &self.session_path("/url"),
            Some(&json!({"url": url})),
        );
    }

    /// The address the page shows now (its fragment included).
    fn url(&self) -> String {
        let v = self.call("GET", &self.session_path("/url"), None);
        v.as_str().unwrap_or_default().to_string()
    }

    fn find_all(&self, css: &str) -> Vec<String> {
        let found = self.call(
            "POST",
            &self.session_path("/elements"),
            Some(&json!({"using": "css selector", "value": css})),
        );
        found
            .as_array()
            .unwrap_or_else(|| panic!("elements {css}: {found}"))
            .iter()
            .map(|e| {
                e[ELEMENT_KEY]
                    .as_str()
                    .unwrap_or_else(|| panic!("no element reference in {e}"))
                    .to_string()
            })
            .collect()
    }

    fn find(&self, css: &str) -> String {
        let all = self.find_all(css);
        assert_eq!(all.len(), 1, "exactly one element for {css}");
        all[0].clone()
    }

    fn text(&self, css: &str) -> String {
        let element = self.find(css);
        self.text_of(&element)
    }

    fn text_of(&self, element: &str) -> String {
        let v = self.call(
            "GET",
            &self.session_path(&format!("/element/{element}/text")),
            None,
        );
        v.as_str().unwrap_or_default().to_string()
    }

    fn property(&self, element: &str, name: &str) -> Value {
        self.call(
            "GET",
            &self.session_path(&format!("/element/{element}/property/{name}")),
            None,
        )
    }

    fn send_keys(&self, element: &str, keys: &str) {
        self.call(
            "POST",
            &self.session_path(&format!("/element/{element}/value")),
            Some(&json!({"text": keys})),
        );
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        if let Some(id) = self.session.take() {
            let _ = http(self.port, "DELETE", &format!("/session/{id}"), None);
        }
        let _ = self.driver.kill();
        let _ = self.driver.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

/// What the page shows after a move, read from the DOM as text.
#[derive(Debug)]
struct Page {
    /// criterion name -> the raw weight shown in its row
    weights: Vec<(String, String)>,
    normalised: Vec<String>,
    scores: Vec<String>,
    ranks: Vec<String>,
    ranking: String,
    recommendation: String,
}

fn read_page(b: &Browser, criteria: &[String]) -> Page {
    let weights = criteria
        .iter()
        .enumerate()
        .map(|(i, c)| (c.clone(), b.text(&format!("#w{i}"))))
        .collect();
    let normalised = (0..criteria.len())
        .map(|i| b.text(&format!("#nw{i}")))
        .collect();
    let concepts = b.find_all("[id^=\"live-score-\"]").len();
    Page {
        weights,
        normalised,
        scores: (0..concepts)
            .map(|j| b.text(&format!("#live-score-{j}")))
            .collect(),
        ranks: (0..concepts)
            .map(|j| b.text(&format!("#live-rank-{j}")))
            .collect(),
        ranking: b.text("#live-ranking"),
        recommendation: b.text("#live-recommendation"),
    }
}

/// `stickslip score --json --method METHOD` with every weight the page shows.
fn score_with(page: &Page, method: &str, cwd: &Path) -> Value {
    let mut args: Vec<String> = ["score", "--json", "--samples", "0", "--method", method]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for (name, weight) in &page.weights {
        args.push("--weight".into());
        args.push(format!("{name}={weight}"));
    }
    let out = stickslip(&args, cwd);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `shown` is `value` to `decimals` decimals: within half a unit of the last digit. (Not
/// the string of Rust's `{:.3}`: for an exact tie such as 1/16 the page's `toFixed(3)`
/// rounds half up, 0.063, and Rust's formatter half to even, 0.062.)
fn assert_shown(shown: &str, value: f64, decimals: usize, what: &str) {
    let has = shown.split_once('.').map_or(0, |(_, d)| d.len());
    assert_eq!(has, decimals, "{what}: {shown:?} has {decimals} decimals");
    let parsed: f64 = shown
        .parse()
        .unwrap_or_else(|e| panic!("{what}: {shown:?}: {e}"));
    assert!(
        (parsed - value).abs() <= 0.5 * 10f64.powi(-(decimals as i32)) + 1e-12,
        "{what}: page {shown}, stickslip score {value}"
    );
}

/// The page against `stickslip score` to the decimals the page shows (3).
fn assert_page_is_score(page: &Page, score: &Value, what: &str) {
    println!(
        "{what}: page shows scores {}, ranks {}, {}; recommendation {}",
        page.scores.join(" "),
        page.ranks.join(" "),
        page.ranking,
        page.recommendation
    );
    let criteria = score["criteria"].as_array().unwrap();
    for (i, c) in criteria.iter().enumerate() {
        assert_eq!(page.weights[i].0, c["name"].as_str().unwrap(), "{what}");
        let shown: f64 = page.weights[i].1.parse().unwrap();
        assert_eq!(shown, c["weight"].as_f64().unwrap(), "{what}: weight {i}");
        assert_shown(
            &page.normalised[i],
            c["normalised_weight"].as_f64().unwrap(),
            3,
            &format!("{what}: normalised weight of {}", page.weights[i].0),
        );
    }
    let scores = score["scores"].as_array().unwrap();
    assert_eq!(
        page.scores.len(),
        scores.len(),
        "{what}: one score per concept"
    );
    // TOPSIS closeness lies in [0, 1]: the page shows it to 4 decimals, the others to 3
    let decimals = if score["method"] == "topsis" { 4 } else { 3 };
    for (shown, s) in page.scores.iter().zip(scores) {
        assert_shown(
            shown,
            s.as_f64().unwrap(),
            decimals,
            &format!("{what}: weighted scores {:?}", page.scores),
        );
    }
    let ranks: Vec<String> = score["ranks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.to_string())
        .collect();
    assert_eq!(page.ranks, ranks, "{what}: ranks");
    let ranking: Vec<&str> = score["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(page.ranking, ranking.join(" > "), "{what}: ranking");
    assert_eq!(
        page.recommendation,
        score["recommendation"].as_str().unwrap(),
        "{what}: recommendation"
    );
}

/// Write the report for `method` (`--set "scoring=(method: …)"`) and open it.
fn open_report(root: &Path, method: &str, b: &Browser) -> (String, Vec<String>) {
    let dir = format!("b-{method}");
    // the study file names the method as its RON variant
    let variant = match method {
        "weighted-sum" => "WeightedSum",
        "weighted-product" => "WeightedProduct",
        _ => "Topsis",
    };
    let args: Vec<String> = [
        "report",
        "--out",
        &dir,
        "--format",
        "html",
        "--quiet",
        "--set",
        &format!("scoring=(method: {variant})"),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let out = stickslip(&args, root);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page_path = std::fs::canonicalize(root.join(&dir).join("report.html")).unwrap();
    let url = format!("file://{}", page_path.display()).replace(' ', "%20");
    b.navigate("about:blank");
    b.navigate(&url);
    let sliders = b.find_all("input.weight[type=range]");
    let criteria: Vec<String> = sliders
        .iter()
        .map(|s| {
            b.property(s, "dataset")["criterion"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    assert_eq!(criteria.len(), 14, "Table 11's 14 criteria: {criteria:?}");
    (url, criteria)
}

#[test]
#[ignore] // needs chromium and chromedriver: .ci/run installs them
fn moving_a_weight_slider_ranks_like_stickslip_score() {
    let root = scratch("sliders");
    let b = Browser::start(root.join("profile"));
    let method = "weighted-sum";
    let (url, criteria) = open_report(&root, method, &b);
    let slider = |name: &str| b.find(&format!("input.weight[data-criterion=\"{name}\"]"));

    // as loaded: equal weights, the report's own ranking (thesis Table 11: 84, 90, 83)
    let page = read_page(&b, &criteria);
    assert_page_is_score(&page, &score_with(&page, method, &root), "as loaded");
    assert_eq!(page.scores, ["6.000", "6.429", "5.929"]);
    assert_eq!(page.recommendation, "Swivel sub");

    // move 1: Cost three steps right (step 0.5): 1 -> 2.5. Weight stability says no Cost
    // weight changes the winner; the swivel sub (cost score 8) gains.
    let cost = slider("Cost");
    b.send_keys(&cost, &ARROW_RIGHT.repeat(3));
    assert_eq!(b.property(&cost, "value"), json!("2.5"));
    let page = read_page(&b, &criteria);
    assert_eq!(page.weights[0].1, "2.5");
    assert_page_is_score(&page, &score_with(&page, method, &root), "Cost = 2.5");
    assert_eq!(page.recommendation, "Swivel sub");

    // move 2: Cost to the slider's start (Home = 0), then one step right and back left:
    // without cost the PDM tool and the rotating IRN tie (78/13 each) and share rank 2
    b.send_keys(&cost, HOME);
    b.send_keys(&cost, &format!("{ARROW_RIGHT}{ARROW_LEFT}"));
    let page = read_page(&b, &criteria);
    assert_eq!(page.weights[0].1, "0");
    assert_page_is_score(&page, &score_with(&page, method, &root), "Cost = 0");
    assert_eq!(page.ranks, ["2", "1", "2"]);

    // move 3: Consequence of Failure four steps right, 1 -> 3: above its stability limit
    // (2.4 with the other weights at 1) the rotating IRN (score 8 against 3 and 4) leads
    let consequence = slider("Consequence of Failure");
    b.send_keys(&consequence, &ARROW_RIGHT.repeat(4));
    let page = read_page(&b, &criteria);
    assert_eq!(page.weights[3].1, "3");
    let score = score_with(&page, method, &root);
    assert_page_is_score(&page, &score, "Cost = 0, Consequence of Failure = 3");
    assert_eq!(page.recommendation, "Rotating IRN");
    assert_eq!(page.ranking, "Rotating IRN > Swivel sub > PDM tool");
    // the static row is still the report's (Rust) result with the report's weights
    assert!(b.text("#rust-recommendation").starts_with("Swivel sub"));

    // a shared link: the fragment sets the sliders on load
    // (from another page: a fragment change alone would not reload the document)
    b.navigate("about:blank");
    b.navigate(&format!("{url}#weight=consequence%20of%20failure:3"));
    let page = read_page(&b, &criteria);
    assert_eq!(page.weights[3].1, "3");
    assert_page_is_score(&page, &score_with(&page, method, &root), "#weight=…:3");
    assert_eq!(page.recommendation, "Rotating IRN");

    // the weighted product and TOPSIS: the page recomputes with the study's method, as
    // loaded, after moves, and with a weight at 0 (which the weighted product skips and
    // TOPSIS drops from the distances)
    for method in ["weighted-product", "topsis"] {
        let (url, criteria) = open_report(&root, method, &b);
        let page = read_page(&b, &criteria);
        assert_page_is_score(
            &page,
            &score_with(&page, method, &root),
            &format!("{method}, as loaded"),
        );
        let cost = slider("Cost");
        b.send_keys(&cost, &ARROW_RIGHT.repeat(5));
        let consequence = slider("Consequence of Failure");
        b.send_keys(&consequence, &ARROW_RIGHT.repeat(6));
        let page = read_page(&b, &criteria);
        assert_eq!(page.weights[0].1, "3.5");
        assert_page_is_score(
            &page,
            &score_with(&page, method, &root),
            &format!("{method}, moved"),
        );
        b.send_keys(&cost, HOME);
        let page = read_page(&b, &criteria);
        assert_eq!(page.weights[0].1, "0");
        assert_page_is_score(
            &page,
            &score_with(&page, method, &root),
            &format!("{method}, Cost = 0"),
        );
        b.navigate("about:blank");
        b.navigate(&format!(
            "{url}#weight=cost:4,consequence%20of%20failure:0.5"
        ));
        let page = read_page(&b, &criteria);
        assert_page_is_score(
            &page,
            &score_with(&page, method, &root),
            &format!("{method}, link"),
        );
    }
    drop(b);
    let _ = std::fs::remove_dir_all(&root);
}

/// The `--weight "NAME=W"` arguments of the command the page shows.
fn weights_of_command(command: &str) -> Vec<String> {
    command
        .split("--weight \"")
        .skip(1)
        .map(|rest| rest.split('"').next().unwrap_or_default().to_string())
        .collect()
}

#[test]
#[ignore] // needs chromium and chromedriver: .ci/run installs them
fn a_moved_slider_is_shared_as_a_link_and_as_the_command_that_ranks_the_same() {
    let root = scratch("sliders-share");
    let b = Browser::start(root.join("profile"));
    let method = "weighted-sum";
    let (url, criteria) = open_report(&root, method, &b);
    let slider = |name: &str| b.find(&format!("input.weight[data-criterion=\"{name}\"]"));

    // as loaded: nothing moved, no fragment, the command is the study's own ranking
    assert_eq!(b.text("#live-command"), "stickslip score");
    assert!(!b.url().contains('#'), "{}", b.url());

    // Cost 1 -> 2.5 and Consequence of Failure 1 -> 3 (step 0.5)
    b.send_keys(&slider("Cost"), &ARROW_RIGHT.repeat(3));
    b.send_keys(&slider("Consequence of Failure"), &ARROW_RIGHT.repeat(4));
    let command = b.text("#live-command");
    assert_eq!(
        command,
        "stickslip score --weight \"Cost=2.5\" --weight \"Consequence of Failure=3\""
    );
    assert!(
        b.url()
            .ends_with("#weight=Cost:2.5,Consequence%20of%20Failure:3"),
        "{}",
        b.url()
    );
    // the command, run, ranks as the page does
    let page = read_page(&b, &criteria);
    let mut args: Vec<String> = ["score", "--json", "--samples", "0", "--method", method]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for w in weights_of_command(&command) {
        args.push("--weight".into());
        args.push(w);
    }
    let out = stickslip(&args, &root);
    assert_eq!(out.status.code(), Some(0), "{args:?}");
    let score: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_page_is_score(&page, &score, "the shown command");

    // the link opened afresh gives the same page
    let shared = b.url();
    b.navigate("about:blank");
    b.navigate(&shared);
    assert_eq!(read_page(&b, &criteria).scores, page.scores);

    // a link with names the command would refuse: `s` starts Simplicity, Safety and
    // Stability; `zzz` names nothing; a negative weight is not a weight. Each is listed as
    // ignored and leaves its slider alone; `cost:3` is applied.
    b.navigate("about:blank");
    b.navigate(&format!("{url}#weight=s:2,zzz:1,maint:-1,cost:3"));
    let ignored = b.text("#live-ignored");
    assert!(ignored.starts_with("Ignored in the link: "), "{ignored}");
    assert!(
        ignored.contains("\u{201c}s\u{201d} (ambiguous: Simplicity, Safety, Stability)"),
        "{ignored}"
    );
    assert!(
        ignored.contains("\u{201c}zzz\u{201d} (no such criterion)"),
        "{ignored}"
    );
    assert!(ignored.contains("maint:-1"), "{ignored}");
    let page = read_page(&b, &criteria);
    let raw: Vec<&str> = page.weights.iter().map(|(_, w)| w.as_str()).collect();
    assert_eq!(raw[0], "3", "Cost from the link");
    assert!(raw[1..].iter().all(|w| *w == "1"), "{raw:?}");
    assert_eq!(
        b.text("#live-command"),
        "stickslip score --weight \"Cost=3\""
    );
    drop(b);
    let _ = std::fs::remove_dir_all(&root);
}
