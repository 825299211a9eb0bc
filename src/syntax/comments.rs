//! Comments, collected from the parse tree and handed out to statements in
//! source order.

use super::ast::Comment;
use super::grammar::Rule;
use pest::iterators::Pair;

/// The comments of a file, in source order, with a cursor: each comment is
/// given to exactly one statement (or left for the end of the file).
pub(crate) struct CommentQueue {
    comments: Vec<Comment>,
    next: usize,
    /// Byte offsets of the line starts, to tell "on the same line".
    line_starts: Vec<u32>,
}

impl CommentQueue {
    pub fn collect<'i>(pairs: impl Iterator<Item = Pair<'i, Rule>>, source: &str) -> CommentQueue {
        let mut comments: Vec<Comment> = pairs
            .filter(|p| p.as_rule() == Rule::COMMENT)
            .map(|p| Comment {
                text: p.as_str().trim_end().to_string(),
                span: p.as_span().into(),
            })
            .collect();
        comments.sort_by_key(|c| c.span.start);
        comments.dedup_by_key(|c| c.span.start);
        let line_starts = std::iter::once(0)
            .chain(source.match_indices('\n').map(|(i, _)| i as u32 + 1))
            .collect();
        CommentQueue {
            comments,
            next: 0,
            line_starts,
        }
    }

    fn line_of(&self, offset: u32) -> usize {
        self.line_starts.partition_point(|&s| s <= offset)
    }

    /// The start of the comment that ends exactly at `offset`, if any.
    pub fn ending_at(&self, offset: usize) -> Option<usize> {
        let i = self
            .comments
            .partition_point(|c| (c.span.end as usize) < offset);
        let c = self.comments.get(i)?;
        (c.span.end as usize == offset).then_some(c.span.start as usize)
    }

    /// Every comment not yet given out that starts before `offset`.
    pub fn before(&mut self, offset: u32) -> Vec<Comment> {
        let start = self.next;
        while self.next < self.comments.len() && self.comments[self.next].span.start < offset {
            self.next += 1;
        }
        self.comments[start..self.next].to_vec()
    }

    /// The comments inside a statement ending at `end`, and the comments that
    /// follow it on the same line.
    pub fn trailing(&mut self, end: u32) -> Vec<Comment> {
        let mut taken = self.before(end);
        let line = self.line_of(end.saturating_sub(1));
        while let Some(c) = self.comments.get(self.next)
            && self.line_of(c.span.start) == line
        {
            taken.push(c.clone());
            self.next += 1;
        }
        taken
    }

    /// Every comment not yet given out.
    pub fn rest(&mut self) -> Vec<Comment> {
        self.before(u32::MAX)
    }
}

impl Comment {
    /// Whether it is a `//` comment, which runs to the end of its line.
    pub fn is_line(&self) -> bool {
        self.text.starts_with("//")
    }
}
