//! Math family interpreter tests.

use mxjit::interp::eval_str;
use mxjit::types::Value;
use mxjit_runtime::ShadingContext;

/// Scratch: dumps every output of $MXDOC at the bake uvs of an $MXN x $MXN image.
#[test]
#[ignore]
fn dump() {
    let Ok(path) = std::env::var("MXDOC") else {
        return;
    };
    let n: usize = std::env::var("MXN").unwrap().parse().unwrap();
    let outs = std::env::var("MXOUTS").unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let mut s = String::new();
    for o in outs.split(',') {
        for row in 0..n {
            for col in 0..n {
                let u = (col as f32 + 0.5) / n as f32;
                let v = 1.0 - (row as f32 + 0.5) / n as f32;
                let r = eval_str::<f32>(&text, o, &ShadingContext::bake(u, v), false);
                let l: Vec<f32> = match r {
                    Ok(Some(Value::Floats(_, l))) => l,
                    Ok(Some(Value::Integer(i))) => vec![i as f32],
                    Ok(Some(Value::Boolean(b))) => vec![b as u8 as f32],
                    other => panic!("{o}: {other:?}"),
                };
                s += &format!("{o} {row} {col}");
                for x in l {
                    s += &format!(" {:08x}", x.to_bits());
                }
                s += "\n";
            }
        }
    }
    std::fs::write(std::env::var("MXDUMP").unwrap(), s).unwrap();
}
