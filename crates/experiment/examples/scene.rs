//! Prints the scene of a state given as a URL query, for a quick look.

use experiment::{Controls, PLOTS, ReadoutKey, analyse, announcement, descriptions, scene};

fn main() {
    let query = std::env::args().nth(1).unwrap_or_default();
    let (controls, notices) = Controls::from_query(&query);
    for notice in notices {
        println!("notice: {}", notice.message);
    }
    match analyse(&controls) {
        Ok(analysis) => {
            let scene = scene(&analysis);
            println!("J = {:?}", scene.jacobian);
            for (key, value) in ReadoutKey::ALL.iter().zip(&scene.readouts) {
                println!("{}: {value} {}", key.label(), key.unit());
            }
            println!("{}", scene.status);
            println!("{}", announcement(&analysis));
            for (spec, description) in PLOTS.iter().zip(descriptions(&analysis)) {
                println!("{}: {description}", spec.title);
            }
        }
        Err(error) => println!("error: {error}"),
    }
}
