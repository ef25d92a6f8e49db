//! Constructs of languages other than BC that Cplus2ASP reads in its other modes (C+,
//! BC+, BC+ with observation streams) or that are its own escapes (Lua, raw ASP): each
//! gets an error at the construct that names it, the language it belongs to, and what
//! to write in BC instead. One table, so that every reader of a word says the same.

use super::*;

/// A word that starts or continues a law in another language, and what it gets.
pub(super) fn law_word(word: &str) -> Option<&'static str> {
    Some(match word {
        "may" => {
            "'may cause' belongs to C+, not BC; C+'s 'A may cause F if G' is BC's 'default F after A & G'"
        }
        "unless" => {
            "'unless' belongs to C+ with abnormalities (abAction), not BC; in BC write the exception as an 'ifcons' condition, or make the effect a 'default'"
        }
        "always" => {
            "'always' belongs to C+, not BC; C+'s 'always F' is BC's 'false after -F' (no action is done where F is false)"
        }
        "possibly" => {
            "'possibly caused' belongs to C+, not BC; C+'s 'possibly caused F if G' is BC's 'default F if G' (add 'after H' for a dynamic one)"
        }
        "increments" | "decrements" => {
            "'increments' and 'decrements' belong to C+'s additive fluents, not BC; in BC make the fluent an inertialFluent(0..N) and write 'a causes x = V + K if x = V'"
        }
        "assuming" => {
            "'assuming' belongs to C+ as Cplus2ASP's C+ mode reads it, not BC; BC's clauses are 'if', 'ifcons', 'after' and 'where'"
        }
        "when" => {
            "'when' belongs to C+ as Cplus2ASP's C+ mode reads it, not BC; BC's clauses are 'if', 'ifcons', 'after' and 'where'"
        }
        "following" => {
            "'following' belongs to C+ as Cplus2ASP's C+ mode reads it, not BC; BC's clauses are 'if', 'ifcons', 'after' and 'where'"
        }
        "observed" => {
            "'observed' laws belong to BC+ with observation streams, not BC; state what is observed in a query ('0: F') or under ':- initial'"
        }
        "strong" | "strong_noconcurrency" => {
            "'strong noconcurrency' belongs to C+ and BC+, not BC; in BC write 'noconcurrency'"
        }
        _ => return None,
    })
}

/// A kind of constant of another language, and what it gets.
pub(super) fn constant_kind(word: &str) -> Option<&'static str> {
    Some(match word {
        "additiveFluent" | "additiveAction" => {
            "additive constants ('additiveFluent', 'additiveAction') belong to C+, not BC; in BC declare an inertialFluent(0..N) and write each change as 'a causes x = V + K if x = V'"
        }
        "abAction" => {
            "'abAction' belongs to C+ with abnormalities, not BC; in BC declare an action, and write an exception as an 'ifcons' condition or a 'default'"
        }
        "attribute" | "attributeOf" => {
            "attributes of actions ('attribute(S) of A') belong to C+, not BC; in BC give the action the argument instead: declare 'a(S) :: action'"
        }
        "externalAction" | "externalFluent" => {
            "external constants belong to BC+, not BC; in BC declare an action or an inertialFluent and set it in a query or under ':- initial'"
        }
        _ => return None,
    })
}

/// A directive of another language (`:- maxAdditive`), or a Cplus2ASP code block
/// opened as a directive (`:- begin_lua.`), and what it gets.
pub(super) fn directive(word: &str, rest: Cursor<'_>) -> Option<&'static str> {
    Some(match word {
        "maxAdditive" | "maxAFValue" => {
            "':- maxAdditive' belongs to C+'s additive fluents, not BC; in BC a fluent's values are the range of its declaration"
        }
        "begin_lua" | "end_lua" => LUA_BLOCK,
        "begin" if peek_keyword(rest, "lua") => LUA_BLOCK,
        "begin_asp" | "begin_f2lp" | "begin_python" | "end_asp" | "end_f2lp" | "end_python" => {
            CODE_BLOCK
        }
        "begin" => CODE_BLOCK,
        _ => return None,
    })
}

/// What a Lua call in a term gets.
pub(super) const LUA_CALL: &str = "'@f(...)' calls a Lua function: that is Cplus2ASP's scripting, not BC; steward runs no embedded code, so compute the value with BC's arithmetic (+ - * / mod abs) or declare it as an object";

/// What a Lua block gets.
pub(super) const LUA_BLOCK: &str = "Lua blocks ('#begin_lua ... #end_lua.') are Cplus2ASP's scripting for clingo, not BC; steward runs no embedded code: compute such values with BC's arithmetic (+ - * / mod abs), or declare them as objects";

/// What another block of code gets.
pub(super) const CODE_BLOCK: &str = "blocks of ASP, F2LP or Python code are Cplus2ASP's escapes from BC, not BC; steward translates BC only: write their rules as BC laws";

/// An item that starts with `#`: Cplus2ASP's code blocks.
pub(super) fn hash_item(i: Cursor<'_>) -> Option<&'static str> {
    let word = i.strip_prefix('#')?;
    if word.starts_with("begin_lua") || word.starts_with("end_lua") {
        Some(LUA_BLOCK)
    } else if word.starts_with("begin_") || word.starts_with("end_") {
        Some(CODE_BLOCK)
    } else {
        None
    }
}

/// Fails at the next word if it starts a law of another language (`always`,
/// `possibly caused`, `observed`, `strong noconcurrency`).
pub(super) fn refuse_law_start(i: Cursor<'_>) -> R<'_, ()> {
    let (at, ()) = skip(i)?;
    if let Ok((rest, word)) = ident_raw(at)
        && let Some(message) = law_word(word)
        && match word {
            "always" | "observed" | "strong_noconcurrency" => true,
            "possibly" => peek_keyword(rest, "caused"),
            "strong" => peek_keyword(rest, "noconcurrency"),
            _ => false,
        }
    {
        return fail(at, message);
    }
    Ok((i, ()))
}

/// Fails at the next word if it continues a law of another language (`may cause`,
/// `unless`, `increments`, `when`, `<-`).
pub(super) fn refuse_clause_word(i: Cursor<'_>) -> R<'_, ()> {
    let (at, ()) = skip(i)?;
    if let Ok((rest, word)) = ident_raw(at)
        && let Some(message) = law_word(word)
        && match word {
            "may" => peek_keyword(rest, "cause"),
            "unless" | "increments" | "decrements" | "assuming" | "when" | "following" => true,
            _ => false,
        }
    {
        return fail(at, message);
    }
    if at.starts_with("<-") && !at.starts_with("<->") {
        return fail(
            at,
            "'F <- G' is not BC (Cplus2ASP reads it in no BC mode); write 'F if G'",
        );
    }
    Ok((i, ()))
}
