//! The autosave's rules in a key-value store, as a browser's localStorage holds them: the
//! same recovery and keep-aside behaviour as in a directory (the tests in `mod.rs`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::*;
use crate::platform::storage::{Flat, KeyValue, Memory};

const DIR: &str = "localStorage:shadelab";

fn scene(shininess: f32) -> Scene {
    let mut scene = Scene::default();
    scene.objects[0].material.shininess = shininess;
    scene
}

/// A store with a handle to look inside it.
fn store(limit: Option<usize>) -> (Arc<Memory>, Box<dyn Storage>) {
    let memory = Arc::new(Memory::with_limit(limit));
    let storage = Box::new(Flat::new(memory.clone(), "page"));
    (memory, storage)
}

fn start(memory: &Arc<Memory>) -> (Autosave, LastSession) {
    Autosave::start_in(
        Box::new(Flat::new(memory.clone(), "page")),
        PathBuf::from(DIR),
    )
}

fn key(name: &str) -> String {
    format!("{DIR}/{name}")
}

#[test]
fn a_restart_without_a_clean_exit_offers_the_scene_and_a_clean_one_reopens_it() {
    let (memory, storage) = store(None);
    let (mut autosave, last) = Autosave::start_in(storage, PathBuf::from(DIR));
    assert_eq!(last, LastSession::nothing());
    assert_eq!(memory.get(&key("session.lock")).as_deref(), Some("page"));
    let edited = scene(42.0);
    autosave.tick(&edited, 1.0);
    assert!(
        memory.get(&key("autosave.ron")).is_none(),
        "saved before the delay"
    );
    autosave.tick(&edited, 1.0 + DELAY.as_secs_f64());
    let text = memory.get(&key("autosave.ron")).expect("autosaved");
    assert_eq!(
        crate::scene::parse_scene(&text, Path::new("a.ron")).expect("parses"),
        edited
    );
    // A page reload: nothing closed the session, so it reads as a crash.
    drop(autosave);
    let (mut again, last) = start(&memory);
    assert_eq!(last.ending, Ending::Crashed);
    assert_eq!(last.reopens(), None);
    let offer = last.offer().expect("offered");
    assert_eq!(offer.scene, edited);
    assert!(
        offer.written.is_some(),
        "the store keeps when it was written"
    );
    again.finish(&edited);
    assert!(memory.get(&key("session.lock")).is_none());
    let (_, last) = start(&memory);
    assert_eq!(last.reopens(), Some(&edited));
}

#[test]
fn a_corrupt_entry_is_kept_aside_with_a_sentence_and_the_version_before_is_offered() {
    let (memory, storage) = store(None);
    let (mut autosave, _) = Autosave::start_in(storage, PathBuf::from(DIR));
    autosave.save(&scene(5.0));
    autosave.save(&scene(6.0));
    autosave.finish(&scene(6.0));
    memory
        .set(&key("autosave.ron"), "(version: 3, objects: [ garbage")
        .expect("set");
    let (_, last) = start(&memory);
    assert_eq!(last.unreadable.len(), 1);
    let sentence = last.unreadable[0].describe();
    assert!(
        sentence.starts_with(&format!(
            "The last session's autosave could not be read: {DIR}/autosave.ron:1:"
        )),
        "{sentence}"
    );
    let kept = last.unreadable[0].kept_as.clone().expect("kept aside");
    assert!(
        sentence.contains(&format!("It is kept as {}.", kept.display())),
        "{sentence}"
    );
    let kept_key = kept.to_string_lossy().into_owned();
    assert!(
        kept_key.starts_with(&key("autosave.unreadable-")),
        "{kept_key}"
    );
    assert_eq!(
        memory.get(&kept_key).as_deref(),
        Some("(version: 3, objects: [ garbage")
    );
    assert!(
        memory.get(&key("autosave.ron")).is_none(),
        "out of the rotation"
    );
    let offer = last.offer().expect("the version before");
    assert_eq!((offer.scene, offer.newest), (scene(5.0), false));
    // Broken at every start: at most LIMIT are kept.
    for _ in 0..kept_aside::LIMIT + 2 {
        memory.set(&key("autosave.ron"), "not RON").expect("set");
        let _ = start(&memory);
    }
    let kept = kept_aside::list_in(
        &Flat::new(memory.clone(), "page"),
        Path::new(DIR),
        UNREADABLE,
    );
    assert_eq!(kept.len(), kept_aside::LIMIT);
}

#[test]
fn a_full_store_is_a_sentence_and_the_last_version_stays() {
    let (memory, storage) = store(Some(12_000));
    let (mut autosave, _) = Autosave::start_in(storage, PathBuf::from(DIR));
    assert_eq!(autosave.save(&scene(5.0)), None, "a small scene fits");
    let mut big = scene(6.0);
    big.objects = vec![big.objects[0].clone(); 40];
    let problem = autosave.save(&big).expect("too big for the store");
    assert!(
        problem.starts_with("autosave failed: cannot write") && problem.contains("full"),
        "{problem}"
    );
    let text = memory.get(&key("autosave.ron")).expect("the last version");
    assert_eq!(
        crate::scene::parse_scene(&text, Path::new("a.ron")).expect("parses"),
        scene(5.0)
    );
    assert!(
        !memory.keys().iter().any(|k| k.ends_with(".tmp")),
        "no temporary left"
    );
}

#[test]
fn a_declined_autosave_is_kept_aside_in_the_store_until_a_clean_exit() {
    let (memory, storage) = store(None);
    let (mut autosave, _) = Autosave::start_in(storage, PathBuf::from(DIR));
    autosave.save(&scene(7.0));
    drop(autosave);
    let (autosave, last) = start(&memory);
    let offer = last.offer().expect("offered");
    let kept = autosave.decline(&offer.path).expect("kept aside");
    assert!(
        kept.to_string_lossy()
            .starts_with(&key("autosave.declined-"))
    );
    assert!(memory.get(&key("autosave.ron")).is_none());
    let (mut autosave, _) = start(&memory);
    assert!(
        memory.get(&kept.to_string_lossy()).is_some(),
        "lasts a crash"
    );
    autosave.finish(&Scene::default());
    assert!(
        memory.get(&kept.to_string_lossy()).is_none(),
        "gone at a clean exit"
    );
}
