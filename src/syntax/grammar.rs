//! The pest parser generated from `grammar/asm.pest`, its [`Rule`]s, and the
//! facts about rules the rest of `syntax` needs: which carry no meaning, the
//! operator precedence of CSG expressions, the reserved words.
//!
//! This is the ground of `syntax`: it depends on nothing else here, and the
//! builder (`parser.rs`), the pest error bridge (`error.rs`) and the comment
//! queue (`comments.rs`) all depend on it.

use pest::Parser;
use pest::pratt_parser::{Assoc, Op, PrattParser};
use std::sync::LazyLock;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/asm.pest"]
pub(crate) struct AsmParser;

/// The precedence of the CSG operators: `+` and `-` bind loosest, then `&`,
/// then a placement `@ …`.
pub(crate) static PRATT: LazyLock<PrattParser<Rule>> = LazyLock::new(|| {
    PrattParser::new()
        .op(Op::infix(Rule::union_op, Assoc::Left) | Op::infix(Rule::difference_op, Assoc::Left))
        .op(Op::infix(Rule::intersection_op, Assoc::Left))
        .op(Op::postfix(Rule::placement))
});

/// Comments, the end of input, and keywords (`kw_*` rules) carry no meaning
/// in the tree: the rule around a keyword says everything.
pub(crate) fn is_trivia(rule: Rule) -> bool {
    static TRIVIA: LazyLock<Vec<bool>> = LazyLock::new(|| {
        let rules = || Rule::all_rules().iter().copied().chain([Rule::EOI]);
        let mut trivia = vec![false; rules().map(|r| r as usize + 1).max().unwrap_or(0)];
        for rule in rules() {
            trivia[rule as usize] =
                matches!(rule, Rule::COMMENT | Rule::EOI) || format!("{rule:?}").starts_with("kw_");
        }
        trivia
    });
    TRIVIA[rule as usize]
}

/// The reserved words, from the grammar's `kw_*` rules, in order.
pub(crate) fn keywords() -> Vec<String> {
    let mut words: Vec<String> = Rule::all_rules()
        .iter()
        .filter_map(|r| format!("{r:?}").strip_prefix("kw_").map(str::to_string))
        .collect();
    words.sort();
    words
}

/// Whether `word` can name something: the grammar's `ident`, whole.
pub(crate) fn is_name(word: &str) -> bool {
    AsmParser::parse(Rule::ident, word).is_ok_and(|pairs| pairs.as_str() == word)
}

/// Whether `word` is a reserved keyword, by the grammar's own `keyword` rule.
pub(crate) fn is_keyword(word: &str) -> bool {
    AsmParser::parse(Rule::keyword, word).is_ok_and(|pairs| pairs.as_str() == word)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/language.md §10 lists exactly the grammar's keywords: one `kw_`
    /// rule each, every listed word reserved.
    #[test]
    fn the_documented_keywords_are_the_grammars() {
        let docs = include_str!("../../docs/language.md");
        let section = &docs[docs.find("## 10. Keywords").expect("section 10")..];
        let block = section.split("```text").nth(1).expect("the list");
        let listed: std::collections::BTreeSet<&str> = block
            .split("```")
            .next()
            .expect("closed")
            .split_whitespace()
            .collect();
        let rules: std::collections::BTreeSet<String> = keywords().into_iter().collect();
        let listed_owned: std::collections::BTreeSet<String> =
            listed.iter().map(|w| w.to_string()).collect();
        assert_eq!(listed_owned, rules);
        let free: Vec<&&str> = listed.iter().filter(|w| !is_keyword(w)).collect();
        assert!(free.is_empty(), "not reserved: {free:?}");
        let count = format!("These {} words are reserved", listed.len());
        assert!(section.contains(&count), "{count}");
    }
}
