//! Text cut to the room a border or a row has, never silently: what does not fit ends in
//! an ellipsis, and a title first gives up its trailing parenthesis (a note on the title,
//! not its subject).

/// `text` in at most `room` characters: whole when it fits, else cut and ending in `…`.
pub fn ellipsis(text: &str, room: usize) -> String {
    if text.chars().count() <= room {
        return text.to_string();
    }
    if room == 0 {
        return String::new();
    }
    let cut: String = text.chars().take(room - 1).collect();
    format!("{}…", cut.trim_end())
}

/// A title in at most `room` characters: whole when it fits; else without its trailing
/// parenthesis ("Magnitude, road (modes marked, Hz)" → "Magnitude, road") when that fits;
/// else cut with [`ellipsis`].
pub fn title(text: &str, room: usize) -> String {
    if text.chars().count() <= room {
        return text.to_string();
    }
    if let Some(open) = text.rfind(" (")
        && text.ends_with(')')
    {
        let subject = &text[..open];
        if subject.chars().count() <= room {
            return subject.to_string();
        }
    }
    ellipsis(text, room)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_that_does_not_fit_ends_in_an_ellipsis() {
        assert_eq!(ellipsis("abcdef", 6), "abcdef");
        assert_eq!(ellipsis("abcdef", 5), "abcd…");
        assert_eq!(ellipsis("ab cdef", 4), "ab…");
        assert_eq!(ellipsis("θ̇ signal", 3).chars().count(), 3);
        assert_eq!(ellipsis("abc", 1), "…");
        assert_eq!(ellipsis("abc", 0), "");
    }

    #[test]
    fn a_title_gives_up_its_parenthesis_before_it_is_cut() {
        let full = "Magnitude, road, rear 0.142 s later (modes marked, Hz)";
        assert_eq!(title(full, 60), full);
        assert_eq!(title(full, 44), "Magnitude, road, rear 0.142 s later");
        assert_eq!(title(full, 20), "Magnitude, road, re…");
        assert_eq!(title("Phase", 3), "Ph…");
        // A parenthesis inside the title, not at its end, stays.
        assert_eq!(title("a (b) c d e", 8), "a (b) c…");
    }
}
