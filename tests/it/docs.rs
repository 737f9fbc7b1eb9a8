//! The README and the book (`docs/`, mdBook) against the repository: every relative link
//! points at a file that exists, the book's table of contents and its pages agree, and the
//! study-file reference's envelope table is the one the checks use.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

const ENVELOPE_PAGE: &str = "docs/src/reference/envelope.md";
const BEGIN: &str = "<!-- envelope:begin -->";
const END: &str = "<!-- envelope:end -->";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => panic!("cannot read {}: {e}", path.display()),
    }
}

/// Every `.md` file under `dir`, recursively, sorted.
fn markdown_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = match std::fs::read_dir(&d) {
            Ok(e) => e,
            Err(e) => panic!("cannot list {}: {e}", d.display()),
        };
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "md") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The book's pages and the README.
fn documents() -> Vec<PathBuf> {
    let mut docs = markdown_files(&root().join("docs/src"));
    docs.push(root().join("README.md"));
    docs
}

/// The text outside fenced code blocks and inline code spans, line by line (1-based line
/// numbers), so that examples of Markdown inside code are not taken for links.
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<&str> = None;
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        if let Some(f) = fence {
            if trimmed.starts_with(f) {
                fence = None;
            }
            continue;
        }
        if trimmed.starts_with("```") {
            fence = Some("```");
            continue;
        }
        if trimmed.starts_with("~~~") {
            fence = Some("~~~");
            continue;
        }
        // drop inline code spans: text between backticks
        let mut prose = String::new();
        let mut in_code = false;
        for ch in line.chars() {
            if ch == '`' {
                in_code = !in_code;
            } else if !in_code {
                prose.push(ch);
            }
        }
        out.push((i + 1, prose));
    }
    out
}

/// The targets of inline links and images, `[text](target "title")`, and of reference
/// definitions, `[label]: target`, with their line numbers.
fn link_targets(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in prose_lines(text) {
        let trimmed = line.trim_start();
        if trimmed.starts_with('[') {
            let close = trimmed.find(']').unwrap_or(0);
            if let Some(def) = trimmed[close..].strip_prefix("]:") {
                let target = def.split_whitespace().next().unwrap_or("");
                if !target.is_empty() {
                    out.push((n, target.trim_matches(['<', '>']).to_string()));
                    continue;
                }
            }
        }
        let mut rest = line.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let mut depth = 0usize;
            let mut end = after.len();
            for (k, ch) in after.char_indices() {
                match ch {
                    '(' => depth += 1,
                    ')' if depth == 0 => {
                        end = k;
                        break;
                    }
                    ')' => depth -= 1,
                    _ => {}
                }
            }
            let inner = after[..end].trim();
            let target = if let Some(stripped) = inner.strip_prefix('<') {
                stripped.split('>').next().unwrap_or("")
            } else {
                inner.split_whitespace().next().unwrap_or("")
            };
            if !target.is_empty() {
                out.push((n, target.to_string()));
            }
            rest = &after[end.min(after.len())..];
        }
    }
    out
}

/// The file a link target names, relative to the document it is in; `None` for links that
/// are not to a file of the repository (a URL, a pure `#anchor`, an e-mail address).
fn local_file(doc: &Path, target: &str) -> Option<PathBuf> {
    let lower = target.to_ascii_lowercase();
    if lower.starts_with("http://")
        || lower.starts_with("https://")
        || lower.starts_with("mailto:")
        || target.starts_with('#')
    {
        return None;
    }
    let path = target.split(['#', '?']).next().unwrap_or("");
    if path.is_empty() {
        return None;
    }
    let base = doc.parent().unwrap_or(Path::new("."));
    Some(base.join(path))
}

#[test]
fn every_relative_link_in_the_readme_and_the_book_points_at_a_file_that_exists() {
    let mut broken = Vec::new();
    let mut checked = 0;
    for doc in documents() {
        let text = read(&doc);
        for (line, target) in link_targets(&text) {
            let Some(file) = local_file(&doc, &target) else {
                continue;
            };
            checked += 1;
            if !file.exists() {
                let shown = doc
                    .strip_prefix(root())
                    .unwrap_or(&doc)
                    .display()
                    .to_string();
                broken.push(format!("{shown}:{line}: ({target}) -> {}", file.display()));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "{} broken relative link(s):\n{}",
        broken.len(),
        broken.join("\n")
    );
    assert!(
        checked > 50,
        "only {checked} relative links found: is the parser broken?"
    );
}

#[test]
fn the_link_parser_finds_links_and_skips_code_and_urls() {
    let text = "See [a](a.md#x) and ![p](img/p.png \"title\"), [u](https://x.org), [h](#here).\n\
                `[not](code.md)`\n```\n[not](fenced.md)\n```\n[ref]: ref.md\n[nested](b_(1).md)\n";
    let targets: Vec<String> = link_targets(text).into_iter().map(|(_, t)| t).collect();
    assert_eq!(
        targets,
        [
            "a.md#x",
            "img/p.png",
            "https://x.org",
            "#here",
            "ref.md",
            "b_(1).md"
        ]
    );
    let doc = Path::new("docs/src/page.md");
    assert_eq!(
        local_file(doc, "a.md#x"),
        Some(PathBuf::from("docs/src/a.md"))
    );
    assert_eq!(local_file(doc, "https://x.org"), None);
    assert_eq!(local_file(doc, "#here"), None);
}

#[test]
fn every_page_of_the_summary_exists_and_every_page_is_in_the_summary() {
    let src = root().join("docs/src");
    let summary = src.join("SUMMARY.md");
    let text = read(&summary);
    let mut listed = BTreeSet::new();
    let mut missing = Vec::new();
    for (line, target) in link_targets(&text) {
        let Some(file) = local_file(&summary, &target) else {
            continue;
        };
        if !file.exists() {
            missing.push(format!("SUMMARY.md:{line}: {target}"));
        }
        if !listed.insert(file.clone()) {
            missing.push(format!("SUMMARY.md:{line}: {target} is listed twice"));
        }
    }
    assert!(
        missing.is_empty(),
        "the summary lists pages that do not exist:\n{}",
        missing.join("\n")
    );
    let unlisted: Vec<String> = markdown_files(&src)
        .into_iter()
        .filter(|p| p != &summary && !listed.contains(p))
        .map(|p| p.strip_prefix(&src).unwrap_or(&p).display().to_string())
        .collect();
    assert!(
        unlisted.is_empty(),
        "pages under docs/src missing from docs/src/SUMMARY.md (mdBook would not build them):\n{}",
        unlisted.join("\n")
    );
}

#[test]
fn the_envelope_reference_equals_the_envelope_data() {
    let page = read(&root().join(ENVELOPE_PAGE));
    let begin = match page.find(BEGIN) {
        Some(i) => i + BEGIN.len(),
        None => panic!("{ENVELOPE_PAGE} has no {BEGIN} marker"),
    };
    let body = page[begin..].strip_prefix('\n').unwrap_or(&page[begin..]);
    let end = match body.find(END) {
        Some(i) => i,
        None => panic!("{ENVELOPE_PAGE} has no {END} marker after {BEGIN}"),
    };
    let expected = stickslip::present::reference::envelope_markdown();
    let shown = &body[..end];
    if shown != expected {
        let first = shown
            .lines()
            .zip(expected.lines())
            .position(|(a, b)| a != b)
            .map(|i| i + 1)
            .unwrap_or(shown.lines().count().min(expected.lines().count()) + 1);
        panic!(
            "the envelope table in {ENVELOPE_PAGE} differs from the data (first at table line {first}); \
             run `cargo run --no-default-features -- reference` and paste its output between the markers"
        );
    }
}

#[test]
fn the_tests_page_lists_every_module_of_the_integration_tests() {
    // each `mod NAME;` of tests/it/main.rs is named on the book's tests page as `NAME`, and
    // the page names no module that is not there
    let main = read(&root().join("tests/it/main.rs"));
    let modules: BTreeSet<&str> = main
        .lines()
        .filter_map(|l| l.strip_prefix("mod "))
        .filter_map(|l| l.strip_suffix(';'))
        .collect();
    assert!(modules.len() > 10, "{modules:?}");
    let page = read(&root().join("docs/src/contributing/tests.md"));
    let listed: BTreeSet<&str> = page
        .lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split('`').next())
        .collect();
    assert_eq!(
        listed, modules,
        "the module table of docs/src/contributing/tests.md against tests/it/main.rs"
    );
}

/// One example of the book: the command it shows and the lines it quotes as its output.
#[derive(Debug)]
struct Example {
    page: String,
    line: usize,
    command: String,
    quoted: Vec<String>,
}

/// The book's example outputs: a ```` ```text ```` block whose first line is `$ stickslip …`
/// (the command and, below it, what it prints), or a block right after an
/// `<!-- output: stickslip … -->` comment (what that command prints). A line `…` or `...`
/// stands for lines left out; a line ending in ` \` continues the command.
fn examples(page: &Path) -> Vec<Example> {
    let text = read(page);
    let shown = page
        .strip_prefix(root())
        .unwrap_or(page)
        .display()
        .to_string();
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut pending: Option<String> = None;
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i].trim();
        if let Some(c) = l
            .strip_prefix("<!-- output:")
            .and_then(|c| c.strip_suffix("-->"))
        {
            pending = Some(c.trim().to_string());
            i += 1;
            continue;
        }
        if l == "```text" {
            let start = i + 1;
            let mut end = start;
            while end < lines.len() && lines[end].trim() != "```" {
                end += 1;
            }
            let body: Vec<&str> = lines[start..end.min(lines.len())].to_vec();
            if let Some(c) = pending.take() {
                out.push(Example {
                    page: shown.clone(),
                    line: start,
                    command: c,
                    quoted: body.iter().map(|l| l.trim_end().to_string()).collect(),
                });
            } else if body.first().is_some_and(|f| f.starts_with("$ stickslip")) {
                // one example per `$` line: the command, then what it prints up to the next
                let mut k = 0;
                while k < body.len() {
                    let mut c = body[k].trim_start_matches("$ ").to_string();
                    let line = start + k;
                    k += 1;
                    while c.ends_with('\\') && k < body.len() {
                        c.pop();
                        c.push(' ');
                        c.push_str(body[k].trim());
                        k += 1;
                    }
                    let from = k;
                    while k < body.len() && !body[k].starts_with("$ stickslip") {
                        k += 1;
                    }
                    out.push(Example {
                        page: shown.clone(),
                        line,
                        command: c,
                        quoted: body[from..k]
                            .iter()
                            .map(|l| l.trim_end().to_string())
                            .collect(),
                    });
                }
            }
            i = end + 1;
            continue;
        }
        if !l.is_empty() {
            pending = pending.filter(|_| l.starts_with("<!--"));
        }
        i += 1;
    }
    out
}

/// Split a command line as a POSIX shell would for the book's examples: words, `"…"` and
/// `'…'` quoting.
fn words(command: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut quote: Option<char> = None;
    let mut any = false;
    for c in command.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '"' | '\'') => {
                quote = Some(c);
                any = true;
            }
            (None, c) if c.is_whitespace() => {
                if any || !word.is_empty() {
                    out.push(std::mem::take(&mut word));
                }
                any = false;
            }
            (None, c) => {
                word.push(c);
                any = true;
            }
        }
    }
    if any || !word.is_empty() {
        out.push(word);
    }
    out
}

/// The quoted lines that are not, in order, lines of `actual` (stdout then stderr, each line
/// trimmed at the end); `…` skips.
fn missing_lines(quoted: &[String], actual: &str) -> Vec<String> {
    let lines: Vec<&str> = actual.lines().map(str::trim_end).collect();
    let mut at = 0;
    let mut missing = Vec::new();
    for q in quoted {
        let bare = q.trim().trim_start_matches("- ").trim();
        if bare.is_empty() || bare == "…" || bare == "..." {
            continue;
        }
        match lines[at..].iter().position(|l| l == q) {
            Some(k) => at += k + 1,
            None => missing.push(q.clone()),
        }
    }
    missing
}

#[test]
fn the_example_parser_reads_commands_and_quoted_lines() {
    assert_eq!(
        words(
            "stickslip mechanics --set heave.height=\"1e9 m\" --set 'well=Survey(file: \"s.csv\")'"
        ),
        [
            "stickslip",
            "mechanics",
            "--set",
            "heave.height=1e9 m",
            "--set",
            "well=Survey(file: \"s.csv\")"
        ]
    );
    let quoted: Vec<String> = ["a", "…", "c"].iter().map(|s| s.to_string()).collect();
    assert!(missing_lines(&quoted, "a\nb\nc\n").is_empty());
    assert_eq!(missing_lines(&quoted, "c\na\n"), ["c"]);
}

#[test]
fn the_book_s_example_outputs_are_what_the_program_prints() {
    // every example of the book run in the repository's root, as a reader would: each line
    // it quotes must be a line of the output, in order
    let pages = markdown_files(&root().join("docs/src"));
    let all: Vec<Example> = pages.iter().flat_map(|p| examples(p)).collect();
    assert!(all.len() >= 15, "only {} examples found", all.len());
    let failures = std::sync::Mutex::new(Vec::new());
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(e) = all.get(k) else { break };
                let args = words(&e.command);
                assert_eq!(args.first().map(String::as_str), Some("stickslip"), "{e:?}");
                let (_, out, err) = crate::util::stickslip(&args[1..]);
                let missing = missing_lines(&e.quoted, &format!("{out}{err}"));
                if !missing.is_empty() {
                    failures.lock().unwrap().push(format!(
                        "{}:{}: `{}` does not print:\n  {}\n--- it prints:\n{out}{err}",
                        e.page,
                        e.line,
                        e.command,
                        missing.join("\n  ")
                    ));
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(
        failures.is_empty(),
        "{} example(s) of the book differ from the program:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}
