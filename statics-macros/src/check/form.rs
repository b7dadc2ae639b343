//! `form = recursive` is possible only when the tables are numbers: every joint origin and
//! frame placement, every mass and centre of mass and gravity, and no spring in `V`.

use crate::ctxt::Ctxt;
use crate::model::{Form, Model};
use crate::parse::form::RawForm;

/// The model's form, with an error on `recursive` when a number of the tables reads a field.
pub fn form(cx: &mut Ctxt, raw: Option<RawForm>, model: &Model) -> Form {
    match raw {
        None => Form::Auto,
        Some(RawForm::Straight) => Form::Straight,
        Some(RawForm::Recursive(span)) => {
            let why = model
                .variable_kinematics()
                .or_else(|| model.variable_masses());
            if let Some(why) = why {
                cx.error(
                    span,
                    format!("`form = recursive` writes loops over tables of numbers, but {why}: write `form = straight`, or leave `form` out to let the derive choose"),
                );
            }
            Form::Recursive
        }
    }
}
