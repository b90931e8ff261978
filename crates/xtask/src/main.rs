//! Build, serve, test and benchmark the lesson.
fn main() {}
