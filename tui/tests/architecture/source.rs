//! The workspace's Rust sources as the architecture checks read them: each file split into
//! its code (comments and literals blanked, so a word in a comment or a message is not
//! code) and its string literals, with the items under `#[cfg(test)]` left out, since the
//! invariants are about what ships.

use std::path::{Path, PathBuf};

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tui crate lives one folder below the root")
        .to_path_buf()
}

/// One source file, production code only.
pub struct Source {
    /// The path from the workspace root, with `/` separators.
    pub path: String,
    /// Each line of production code, comments and literals blanked, with its number.
    pub code: Vec<(usize, String)>,
    /// Each string literal of production code (its contents, escapes as written), with the
    /// line it starts on.
    pub strings: Vec<(usize, String)>,
}

/// Every `*.rs` file under `folder` (relative to the root), recursively, sorted.
pub fn rust_files(folder: &str) -> Vec<Source> {
    let mut paths = Vec::new();
    collect(&root().join(folder), &mut paths);
    paths.sort();
    assert!(!paths.is_empty(), "no Rust file under {folder}");
    paths
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).expect("a readable source file");
            let relative = path
                .strip_prefix(root())
                .expect("under the root")
                .to_string_lossy()
                .replace('\\', "/");
            let test_file = relative.ends_with("/tests.rs") || relative.contains("/tests/");
            let (code, strings) = if test_file {
                (Vec::new(), Vec::new())
            } else {
                production(&text)
            };
            Source {
                path: relative,
                code,
                strings,
            }
        })
        .collect()
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The text with comments and literals blanked (each literal's characters become spaces,
/// its quotes stay), and the literals' contents apart.
fn blank(text: &str) -> (String, Vec<(usize, String)>) {
    let chars: Vec<char> = text.chars().collect();
    let mut code = String::with_capacity(text.len());
    let mut strings = Vec::new();
    let mut line = 1;
    let mut i = 0;
    let keep = |c: char| if c == '\n' { '\n' } else { ' ' };
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                code.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    code.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    code.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    line += usize::from(chars[i] == '\n');
                    code.push(keep(chars[i]));
                    i += 1;
                }
            }
        } else if let Some(hashes) = raw_string_start(&chars, i) {
            // r"…", r#"…"#, br"…": no escapes, ends at a quote and as many hashes.
            let open = i + chars[i..].iter().position(|&c| c == '"').expect("a quote") + 1;
            code.extend(std::iter::repeat_n(' ', open - i - 1));
            code.push('"');
            let start_line = line;
            let mut content = String::new();
            let mut j = open;
            while j < chars.len() {
                if chars[j] == '"' && (0..hashes).all(|h| chars.get(j + 1 + h) == Some(&'#')) {
                    break;
                }
                line += usize::from(chars[j] == '\n');
                content.push(chars[j]);
                code.push(keep(chars[j]));
                j += 1;
            }
            code.push('"');
            code.extend(std::iter::repeat_n(' ', hashes));
            strings.push((start_line, content));
            i = j + 1 + hashes;
        } else if c == '"' {
            let start_line = line;
            let mut content = String::new();
            code.push('"');
            let mut j = i + 1;
            while j < chars.len() && chars[j] != '"' {
                if chars[j] == '\\' && j + 1 < chars.len() {
                    content.push(chars[j]);
                    code.push(' ');
                    j += 1;
                }
                line += usize::from(chars[j] == '\n');
                content.push(chars[j]);
                code.push(keep(chars[j]));
                j += 1;
            }
            code.push('"');
            strings.push((start_line, content));
            i = j + 1;
        } else if c == '\'' && char_literal_length(&chars, i).is_some() {
            let length = char_literal_length(&chars, i).expect("checked");
            code.push('\'');
            code.extend(std::iter::repeat_n(' ', length - 2));
            code.push('\'');
            i += length;
        } else {
            line += usize::from(c == '\n');
            code.push(c);
            i += 1;
        }
    }
    (code, strings)
}

/// At `i`, the start of a raw string (`r"`, `r#"`, `br"`, …) that is not the end of an
/// identifier: its number of hashes.
fn raw_string_start(chars: &[char], i: usize) -> Option<usize> {
    let previous = i.checked_sub(1).map(|p| chars[p]);
    if previous.is_some_and(|p| p.is_alphanumeric() || p == '_') {
        return None;
    }
    let mut j = i;
    if chars.get(j) == Some(&'b') {
        j += 1;
    }
    if chars.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let hashes = chars[j..].iter().take_while(|&&c| c == '#').count();
    (chars.get(j + hashes) == Some(&'"')).then_some(hashes)
}

/// At a `'`, the length of the char literal that starts there (`'a'`, `'\n'`, `'\u{7f}'`),
/// or None for a lifetime or label.
fn char_literal_length(chars: &[char], i: usize) -> Option<usize> {
    match chars.get(i + 1)? {
        '\\' => {
            // The escaped character, then up to `u{10FFFF}`'s length to the closing quote.
            let close = chars
                .get(i + 3..)?
                .iter()
                .take(10)
                .position(|&c| c == '\'')?;
            Some(close + 4)
        }
        _ => (chars.get(i + 2) == Some(&'\'')).then_some(3),
    }
}

/// The production lines and strings of a file: every item after a `#[cfg(test)]` line is
/// left out, up to its closing brace (or its semicolon).
/// Lines or literals of a file, each with its line number.
type Numbered = Vec<(usize, String)>;

fn production(text: &str) -> (Numbered, Numbered) {
    let (code, strings) = blank(text);
    let mut kept = Vec::new();
    let mut skipped_lines = Vec::new();
    let mut lines = code.lines().enumerate().map(|(n, l)| (n + 1, l));
    while let Some((number, line)) = lines.next() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            skipped_lines.push(number);
            let mut depth = 0i64;
            let mut opened = false;
            for (number, line) in lines.by_ref() {
                skipped_lines.push(number);
                for c in line.chars() {
                    match c {
                        '{' => {
                            depth += 1;
                            opened = true;
                        }
                        '}' => depth -= 1,
                        _ => {}
                    }
                }
                if (opened && depth <= 0) || (!opened && line.trim_end().ends_with(';')) {
                    break;
                }
            }
        } else {
            kept.push((number, line.to_string()));
        }
    }
    let strings = strings
        .into_iter()
        .filter(|(line, _)| !skipped_lines.contains(line))
        .collect();
    (kept, strings)
}

/// Whether `word` occurs in `text` standing alone: not inside a longer identifier or word.
pub fn contains_word(text: &str, word: &str) -> bool {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(word).any(|(at, _)| {
        let before = text[..at].chars().next_back();
        let after = text[at + word.len()..].chars().next();
        let starts_word = word.chars().next().is_some_and(is_word);
        let ends_word = word.chars().next_back().is_some_and(is_word);
        !(starts_word && before.is_some_and(is_word) || ends_word && after.is_some_and(is_word))
    })
}

#[test]
fn the_reader_blanks_comments_and_literals_and_leaves_out_test_items() {
    let text = "fn a() { let s = \"m/s // not a comment\"; } // unsafe here\n\
                /* block\n unsafe */ let c = '\"'; let r = r#\"raw \"q\" \"#;\n\
                #[cfg(test)]\nmod tests {\n    fn t() { let x = \"kg\"; }\n}\nfn b<'a>() {}\n";
    let (code, strings) = production(text);
    let code: String = code.iter().map(|(_, l)| l.clone() + "\n").collect();
    assert!(!code.contains("unsafe"), "{code}");
    assert!(!code.contains("comment"), "{code}");
    assert!(code.contains("fn b<'a>()"), "{code}");
    let strings: Vec<&str> = strings.iter().map(|(_, s)| s.as_str()).collect();
    assert_eq!(strings, ["m/s // not a comment", "raw \"q\" "]);
    assert!(contains_word("a (mm)", "mm") && !contains_word("command", "mm"));
    assert!(contains_word("in m/s²", "m/s²") && !contains_word("in m/s²", "m/s"));
    assert!(!contains_word("phase_deg", "deg") && contains_word("f (Hz)", "Hz"));
}
