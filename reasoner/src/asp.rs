//! The shared typed ASP of `steward-asp`, and its terms converted to and from clingo's
//! symbols.

pub use steward_asp::*;

/// Terms to and from clingo's symbols.
pub trait ClingoTerm: Sized {
    /// The ground term for a clingo symbol, if it is a number, an identifier or a
    /// function term of such (strings and infimum/supremum do not occur here).
    fn from_symbol(s: clingo::Symbol) -> Option<Self>;

    /// The clingo symbol of a ground term.
    fn to_symbol(&self) -> Result<clingo::Symbol, clingo::ClingoError>;
}

impl ClingoTerm for Term {
    fn from_symbol(s: clingo::Symbol) -> Option<Term> {
        use clingo::SymbolType;
        match s.symbol_type().ok()? {
            SymbolType::Number => Some(Term::Int(s.number().ok()? as i64)),
            SymbolType::Function => {
                let name = s.name().ok()?;
                let args = s.arguments().ok()?;
                if args.is_empty() {
                    Some(Term::Sym(name.to_string()))
                } else {
                    let args: Option<Vec<Term>> = args.into_iter().map(Term::from_symbol).collect();
                    Some(Term::Fn(name.to_string(), args?))
                }
            }
            _ => None,
        }
    }

    fn to_symbol(&self) -> Result<clingo::Symbol, clingo::ClingoError> {
        // Making symbols is one thread at a time (`planner::clingo_lock`).
        let _lock = crate::planner::clingo_lock();
        symbol_locked(self)
    }
}

fn symbol_locked(t: &Term) -> Result<clingo::Symbol, clingo::ClingoError> {
    match t {
        Term::Int(n) => Ok(clingo::Symbol::create_number(*n as i32)),
        Term::Sym(s) => clingo::Symbol::create_id(s, true),
        Term::Fn(n, args) => {
            let args = args
                .iter()
                .map(symbol_locked)
                .collect::<Result<Vec<_>, _>>()?;
            clingo::Symbol::create_function(n, &args, true)
        }
        Term::Var(_) | Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => {
            Err(clingo::ClingoError::FFIError {
                msg: "a term with variables has no symbol",
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terms_round_trip_through_clingo_symbols() {
        let t = Term::app("believeobjloc", vec![Term::sym("pepsi1"), Term::Int(3)]);
        assert_eq!(Term::from_symbol(t.to_symbol().unwrap()), Some(t));
    }
}
