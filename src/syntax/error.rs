//! Syntax diagnostics (`asmc::E00xx`) and the pest → miette bridge.

use super::blocks;
use super::grammar::Rule;
use super::span::Span;
use crate::suggest;
use miette::Diagnostic;
use thiserror::Error;

/// A problem found while reading a file.
#[derive(Clone, Debug, Diagnostic, Error, PartialEq)]
pub enum SyntaxError {
    #[error("{message}")]
    #[diagnostic(code(asmc::E0001))]
    Parse {
        message: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: Option<String>,
    },

    #[error("the block of {what} is not closed")]
    #[diagnostic(code(asmc::E0001))]
    Unclosed {
        what: String,
        #[label("opened here, never closed")]
        header: Span,
        #[label("expected its `}}` before this")]
        at: Option<Span>,
        #[help]
        help: String,
    },

    #[error("`{primitive}` has no argument `{name}`")]
    #[diagnostic(code(asmc::E0002))]
    UnknownArgument {
        primitive: &'static str,
        name: String,
        #[label("unknown argument")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{primitive}` is missing its {what}")]
    #[diagnostic(code(asmc::E0003))]
    MissingArgument {
        primitive: &'static str,
        what: &'static str,
        #[label("needs the {what}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{primitive}` takes {expected}")]
    #[diagnostic(code(asmc::E0004))]
    UnexpectedArgument {
        primitive: &'static str,
        expected: &'static str,
        #[label("not expected here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("argument `{name}` is given twice")]
    #[diagnostic(
        code(asmc::E0005),
        help("remove one of the two; each argument is given once")
    )]
    DuplicateArgument {
        name: String,
        #[label("given again here")]
        span: Span,
        #[label("first given here")]
        first: Span,
    },

    #[error("the number `{text}` is too large to represent")]
    #[diagnostic(
        code(asmc::E0006),
        help("numbers must be finite; write the value in a larger unit, or check for a typo")
    )]
    NumberOutOfRange {
        text: String,
        #[label("not a finite number")]
        span: Span,
    },

    #[error("brackets are nested more than {limit} deep")]
    #[diagnostic(
        code(asmc::E0020),
        help(
            "at most {limit} `(`, `[` and `{{` may be open at once; give an inner solid a name with `solid Name = …` and use the name"
        )
    )]
    NestingTooDeep {
        limit: usize,
        #[label("one bracket too many")]
        span: Span,
    },

    #[error("the solid expression is more than {limit} operations deep")]
    #[diagnostic(
        code(asmc::E0021),
        help(
            "an expression's tree may be at most {limit} Booleans and placements deep; split a long chain into named solids (`solid Holes = … + …`) and combine the names"
        )
    )]
    ExpressionTooDeep {
        limit: usize,
        #[label("one operation too many")]
        span: Span,
    },

    #[error("the arithmetic expression is more than {limit} operations deep")]
    #[diagnostic(
        code(asmc::E0022),
        help(
            "an arithmetic expression may be at most {limit} operations deep; name parts of it with `const` (`const half = a + b`) and combine the names"
        )
    )]
    ArithmeticTooDeep {
        limit: usize,
        #[label("one operation too many")]
        span: Span,
    },

    #[error("cannot include `{path}`: {reason}")]
    #[diagnostic(
        code(asmc::E0030),
        help("the path is relative to the including file's directory")
    )]
    IncludeUnreadable {
        path: String,
        reason: String,
        #[label("{reason}")]
        span: Span,
    },

    #[error("`{path}` includes itself")]
    #[diagnostic(code(asmc::E0031))]
    IncludeCycle {
        path: String,
        #[label("included again here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the included file declares other units than the file including it")]
    #[diagnostic(
        code(asmc::E0032),
        help(
            "an included file reads its numbers in the including file's units: declare the same `units` line in both, or none in the included file"
        )
    )]
    IncludedUnits {
        #[label("these units")]
        span: Span,
        #[label("the including file's")]
        including: Span,
    },

    #[error("internal error: the parser built a tree the compiler does not understand ({detail})")]
    #[diagnostic(
        code(asmc::E0099),
        help("this is a bug in asmc; please report it with the file that caused it")
    )]
    Malformed {
        detail: String,
        #[label("here")]
        span: Span,
    },
}

impl SyntaxError {
    /// The error of a text read at offset `base` of the program's sources:
    /// the parser's errors (the only ones not built on the tree's spans)
    /// moved there.
    pub(crate) fn shifted(mut self, base: usize) -> SyntaxError {
        let by = |span: &mut Span| {
            if !span.is_synthetic() {
                *span = Span::new(span.start as usize + base, span.end as usize + base);
            }
        };
        match &mut self {
            SyntaxError::Parse { span, .. } | SyntaxError::NestingTooDeep { span, .. } => by(span),
            SyntaxError::Unclosed { header, at, .. } => {
                by(header);
                at.iter_mut().for_each(by);
            }
            _ => {}
        }
        self
    }

    pub(crate) fn malformed(detail: impl Into<String>, span: Span) -> SyntaxError {
        SyntaxError::Malformed {
            detail: detail.into(),
            span,
        }
    }

    /// A block not closed before `offset`, where the parser found `found`.
    fn unclosed(block: blocks::Unclosed, source: &str, offset: usize, found: &str) -> SyntaxError {
        let (at, before) = if found.is_empty() {
            (None, "the end of the file".to_string())
        } else {
            let line = source[..offset].matches('\n').count() + 1;
            let span = Span::new(offset, offset + found.len());
            (
                Some(span),
                format!("{} on line {line}", found_phrase(found)),
            )
        };
        SyntaxError::Unclosed {
            help: match block.missing {
                1 => format!("add the `}}` that closes it before {before}"),
                n => format!(
                    "add the `}}` that closes it before {before}; the file has {n} more `{{` than `}}`"
                ),
            },
            what: block.what,
            header: block.header,
            at,
        }
    }

    /// Translate a pest error into a diagnostic that names what was expected in words.
    pub(crate) fn from_pest(err: &pest::error::Error<Rule>, source: &str) -> SyntaxError {
        let offset = match err.location {
            pest::error::InputLocation::Pos(p) => p,
            pest::error::InputLocation::Span((s, _)) => s,
        };
        let mut expected: Vec<String> = Vec::new();
        let mut push = |s: String| {
            if !expected.contains(&s) {
                expected.push(s);
            }
        };
        if let pest::error::ErrorVariant::ParsingError { positives, .. } = &err.variant {
            for rule in positives {
                if let Some(phrase) = describe(*rule) {
                    push(phrase.to_string());
                }
            }
        }
        if let Some(attempts) = err.parse_attempts() {
            // `ParsingToken` is not exported; literal tokens are its `Sensitive`
            // variant. Only punctuation is worth naming: keywords and units come
            // from their rules, and whitespace or number internals are noise.
            for token in attempts.expected_tokens() {
                let text = token.to_string();
                if format!("{token:?}").starts_with("Sensitive")
                    && PUNCTUATION.contains(&text.as_str())
                {
                    push(format!("`{text}`"));
                }
            }
        }
        let found = found_at(source, offset);
        if expected.iter().any(|e| e == "`}`")
            && let Some(block) = blocks::unclosed_at(source, offset)
        {
            return SyntaxError::unclosed(block, source, offset, &found);
        }
        // A word where a joint's kind or axis may stand is meant for one:
        // the rest of what could follow (its limits, the next member) is noise.
        if let pest::error::ErrorVariant::ParsingError { positives, .. } = &err.variant
            && found.starts_with(|c: char| c.is_ascii_alphabetic())
            && !super::grammar::is_keyword(&found)
            && let Some(lead) = [Rule::joint_kind, Rule::joint_axis]
                .into_iter()
                .find(|r| positives.contains(r))
        {
            expected = describe(lead).map(str::to_string).into_iter().collect();
        }
        let span = Span::new(offset, offset + found.len());
        let message = match expected.as_slice() {
            [] => format!("unexpected {}", found_phrase(&found)),
            list => format!("expected {}, found {}", join_or(list), found_phrase(&found)),
        };
        let label = if expected.is_empty() {
            "unexpected here".to_string()
        } else {
            format!("expected {}", join_or(&expected))
        };
        let help = hint(source, offset, &found, &expected);
        SyntaxError::Parse {
            message,
            span,
            label,
            help,
        }
    }
}

/// The token found at `offset`: a word, a number, one symbol, or nothing at the end.
fn found_at(source: &str, offset: usize) -> String {
    let rest = source.get(offset..).unwrap_or("");
    let mut chars = rest.chars();
    let Some(first) = chars.next() else {
        return String::new();
    };
    if first.is_alphanumeric() || first == '_' {
        rest.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '.')
            .collect()
    } else {
        first.to_string()
    }
}

fn found_phrase(found: &str) -> String {
    match found {
        "" => "the end of the file".to_string(),
        "\n" | "\r" => "the end of the line".to_string(),
        s => format!("`{s}`"),
    }
}

const PUNCTUATION: &[&str] = &["{", "}", "(", ")", "[", "]", ",", ":", "=", "..", "@"];

const UNITS: &str =
    "the units are `mm`, `cm`, `m`, `deg`, `rad`, `s` and `ms`, and rates such as `mm/s`, `deg/s2`";

fn hint(source: &str, offset: usize, found: &str, expected: &[String]) -> Option<String> {
    let wants = |s: &str| expected.iter().any(|e| e == s);
    let is_word = found.starts_with(|c: char| c.is_alphabetic() || c == '_');
    if found.is_empty() && wants("`}`") {
        return Some("a block opened with `{` is not closed; add the missing `}`".into());
    }
    if super::grammar::is_keyword(found) && wants("a name") {
        return Some(format!(
            "`{found}` is a keyword and cannot be used as a name"
        ));
    }
    if source[offset..].starts_with("/*") {
        return Some("this block comment is never closed; end it with `*/`".into());
    }
    if is_word && !super::grammar::is_keyword(found) && wants("`joint`") && wants("`tool`") {
        return Some(format!(
            "a robot's dimension (`{found} …`) comes first in its block, before the joints and the tool"
        ));
    }
    if found == "\"" {
        return Some(
            "the closing `\"` is missing; a description ends on the line it starts".into(),
        );
    }
    if found == ";" {
        return Some("remove the `;`: statements need no terminator".into());
    }
    if let Some(help) = foreign_habit(source, offset, found, &wants) {
        return Some(help);
    }
    if found == "(" && wants("an operator (`+`, `-` or `&`)") {
        let word = word_before(source, offset);
        if !word.is_empty() {
            let primitive = suggest::closest(&word, ["box", "cylinder", "prism"]);
            return Some(match primitive {
                Some(p) => format!("`{word}` is not a primitive; did you mean `{p}`?"),
                None => format!(
                    "`{word}` is not a primitive; the primitives are `box`, `cylinder` and `prism`"
                ),
            });
        }
    }
    if is_word {
        let keywords = expected
            .iter()
            .filter_map(|e| e.strip_prefix('`').and_then(|e| e.strip_suffix('`')));
        if let Some(k) = suggest::closest(found, keywords) {
            return Some(format!("did you mean `{k}`?"));
        }
        if wants("a unit such as `mm` or `deg`") {
            return Some(format!("`{found}` is not a unit; {UNITS}"));
        }
    }
    None
}

/// A help for what other languages allow and this one writes otherwise:
/// `#` comments, `'…'` strings, `.5` and `5.`, `name: value`, and
/// `with compliance` before `along`.
fn foreign_habit(
    source: &str,
    offset: usize,
    found: &str,
    wants: &dyn Fn(&str) -> bool,
) -> Option<String> {
    let after = &source[offset + found.len()..];
    let line_after = after.split(['\n', '\r']).next().unwrap_or("");
    let next_word = || {
        line_after
            .split(|c: char| c.is_whitespace() || c == ',' || c == ')')
            .find(|w| !w.is_empty())
            .unwrap_or("…")
            .to_string()
    };
    let before = source[..offset].chars().next_back();
    match found {
        "#" => Some("comments are written `// …`, to the end of the line, or `/* … */`".into()),
        "'" => Some(match line_after.find('\'') {
            Some(end) => format!(
                "descriptions are written in double quotes: `\"{}\"`",
                &line_after[..end]
            ),
            None => "descriptions are written in double quotes: `\"…\"`".into(),
        }),
        "." => {
            let digits: String = after.chars().take_while(char::is_ascii_digit).collect();
            if !digits.is_empty() && !before.is_some_and(|c| c.is_ascii_digit() || c == '.') {
                let sign = if before == Some('-') { "-" } else { "" };
                return Some(format!(
                    "a number starts with a digit: write `{sign}0.{digits}`"
                ));
            }
            if digits.is_empty()
                && before.is_some_and(|c| c.is_ascii_digit())
                && !after.starts_with('.')
            {
                let whole = number_before(source, offset);
                return Some(format!(
                    "a number does not end with `.`: write `{whole}` (or `{whole}.0`)"
                ));
            }
            None
        }
        ":" if !wants("`:`") => {
            let word = word_before(source, offset);
            (!word.is_empty() && !word.starts_with(|c: char| c.is_ascii_digit())).then(|| {
                format!(
                    "remove the `:`: a value follows its name directly, as in `{word} {}`",
                    next_word()
                )
            })
        }
        "along" if source[..offset].trim_end().ends_with("with compliance") => Some(format!(
            "`along` comes before `with compliance`: write `along {} with compliance`",
            next_word()
        )),
        _ => None,
    }
}

/// The name or keyword that ends just before `offset` (spaces between allowed).
fn word_before(source: &str, offset: usize) -> String {
    let before = source[..offset].trim_end();
    before[tail_start(before, |c| c.is_alphanumeric() || c == '_')..].to_string()
}

/// Where the run of characters matching `keep` that ends `text` starts.
fn tail_start(text: &str, keep: impl Fn(char) -> bool) -> usize {
    text.char_indices()
        .rev()
        .find(|&(_, c)| !keep(c))
        .map_or(0, |(i, c)| i + c.len_utf8())
}

/// The digits (and sign) that end at `offset`.
fn number_before(source: &str, offset: usize) -> &str {
    let before = &source[..offset];
    let start = tail_start(before, |c| c.is_ascii_digit());
    let start = if before[..start].ends_with('-') {
        start - 1
    } else {
        start
    };
    &before[start..]
}

fn join_or(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    }
}

/// How a rule reads in "expected …"; `None` for rules that never stand alone.
fn describe(rule: Rule) -> Option<&'static str> {
    use Rule::*;
    Some(match rule {
        EOI => "the end of the file",
        units_decl | kw_units => "`units`",
        include_decl | kw_include => "`include`",
        const_decl | kw_const => "`const`",
        frame_decl | kw_frame => "`frame`",
        kw_in => "`in`",
        solid_decl | kw_solid => "`solid`",
        part_decl | kw_part => "`part`",
        workcell | kw_workcell => "`workcell`",
        program | kw_program => "`program`",
        table_decl | kw_table => "`table`",
        robot_decl | kw_robot => "`robot`",
        robot_kind => {
            "a robot kind (`cylindrical`, `serial`, `dh`, `urdf \"FILE\"` or a library robot such as `ur5e`)"
        }
        dh_kind | kw_dh => "`dh`",
        urdf_kind | kw_urdf => "`urdf \"FILE\"`",
        robot_param => "a robot dimension such as `d1 600`",
        robot_limit => "a limit for every joint such as `amax 180 deg/s2`",
        tip_decl | kw_tip => "`tip`",
        config_decl | kw_config => "`config`",
        joint_axis => "an axis (`x`, `-y`, …) or a direction such as `(0, 0, 1)`",
        joint_origin => "`at (x, y, z)`",
        rpy | kw_rpy => "`rpy (r, p, y)`",
        joint_param | param_name => "a joint parameter (`a`, `alpha`, `d`, `theta` or `zero`)",
        joint_decl | kw_joint => "`joint`",
        joint_kind => "a joint kind (`revolute` or `prismatic`)",
        range_prop | kw_range => "`range`",
        limit_prop | limit_kind => "a limit (`vmax`, `amax` or `jmax`)",
        tool_decl | kw_tool => "`tool`",
        gripper_decl | kw_gripper => "`gripper`",
        opening_prop | kw_opening => "`opening`",
        actuation_prop | kw_actuation => "`actuation`",
        body_prop | kw_body => "`body`",
        fingers_prop | kw_fingers => "`fingers`",
        reach_prop | kw_reach => "`reach`",
        clearance_decl | kw_clearance => "`clearance`",
        stock_decl | kw_stock => "`stock`",
        home_decl | kw_home => "`home`",
        joint_value => "a joint value such as `a2 300`",
        task => "an assembly task such as `AT1 \"…\" { … }`",
        pick_op | kw_pick => "`pick`",
        move_op | kw_move => "`move`",
        rotate_op => "`rotate`",
        place_op | kw_place => "`place`",
        via | kw_via => "`via`",
        linear | kw_linear => "`linear`",
        ident_list => "a list of names",
        along | kw_along => "`along`",
        from | kw_from => "`from`",
        approach | kw_approach => "`approach`",
        depart | kw_depart => "`depart`",
        speed | kw_speed => "`speed`",
        blend | kw_blend => "`blend`",
        compliance | kw_with => "`with compliance`",
        kw_compliance => "`compliance`",
        csg => "a solid",
        union_op | difference_op | intersection_op => "an operator (`+`, `-` or `&`)",
        placement => "`@`",
        primitive | primitive_name => "a primitive (`box`, `cylinder` or `prism`)",
        pattern | pattern_name => "a pattern (`linear` or `polar`)",
        mesh | kw_mesh => "`mesh(\"FILE.stl\")`",
        kw_polar => "`polar`",
        argument => "an argument",
        polygon => "a polygon such as `[(0, 0), (10, 0), (0, 10)]`",
        translate | kw_translate => "`translate`",
        rotate | kw_rotate => "`rotate`",
        pose => "a pose such as `(250, 0, 0)`",
        point3 => "a point such as `(250, 0, 0)`",
        point2 => "a point such as `(10, 0)`",
        range => "a range such as `0..580`",
        quantity | number | sum | product | literal | negation | call => "a number",
        axis => "an axis (`x`, `y`, `z`, `-x`, …)",
        unit | unit_base => "a unit such as `mm` or `deg`",
        string | string_body => "a description in double quotes",
        ident => "a name",
        kw_about => "`about`",
        kw_amax => "`amax`",
        kw_at => "`at`",
        kw_box => "`box`",
        kw_by => "`by`",
        kw_cylinder => "`cylinder`",
        kw_cylindrical => "`cylindrical`",
        kw_jmax => "`jmax`",
        kw_on => "`on`",
        kw_prism => "`prism`",
        kw_prismatic => "`prismatic`",
        kw_revolute => "`revolute`",
        kw_serial => "`serial`",
        kw_to => "`to`",
        kw_vmax => "`vmax`",
        kw_yaw => "`yaw`",
        file | keyword | COMMENT | WHITESPACE | item | workcell_member | robot_member
        | joint_prop | gripper_prop | operation | csg_term | csg_infix | csg_primary
        | transform | ident_char | factor | sum_op | product_op => return None,
    })
}
