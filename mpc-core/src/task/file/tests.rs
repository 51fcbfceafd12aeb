//! The task-file loader over a file written here: what a good file becomes, and that a
//! wrong one names its file, line and key.

use crate::engine::data::Data;
use crate::error::Error;
use crate::task::builtin::TaskName;
use crate::task::file::load::TaskFile;
use crate::task::task_trait::Task;

/// The cart driven 0.3 m along its rail, over the cartpole's model.
const CART: &str = r#"name = "cart-along"
description = "drive the cart 0.3 m"
model = "cartpole.xml"
frame_skip = 2
steps = 40

[[cost]]
name = "cart position - 0.3 m"
residual = { joint = "slider", quantity = "position" }
target = 0.3
weight = 1

[progress]
name = "cart position, m"
residual = { joint = "slider", quantity = "position" }
threshold = 0.25
"#;

fn parsed(text: &str) -> crate::error::Result<TaskFile> {
    TaskFile::parse("/somewhere/tasks/cart.toml", text.to_string())
}

#[test]
fn a_good_file_is_its_name_its_length_its_model_beside_it_and_a_task_over_the_model() {
    let file = parsed(CART).unwrap();
    assert_eq!((file.name(), file.steps()), ("cart-along".to_string(), 40));
    assert_eq!(file.model_path(), std::path::Path::new("/somewhere/tasks/cartpole.xml"), "relative to the file");
    let model = TaskName::Cartpole.model().unwrap();
    let task = file.build(&model).unwrap();
    assert_eq!(task.frame_skip(), 2);
    let mut data = Data::new(&model).unwrap();
    task.reset(&mut data).unwrap();
    data.qpos_mut()[0] = 0.1;
    // the cost is the square of the residual, times its weight; progress reads the joint
    assert!((task.state_cost(&data, &[0.0]) - 0.04).abs() < 1e-12, "{}", task.state_cost(&data, &[0.0]));
    assert_eq!(task.progress(&data), 0.1);
}

#[test]
fn a_name_the_model_lacks_is_refused_at_its_line_and_key_with_the_names_it_has() {
    let file = parsed(&CART.replacen(r#"joint = "slider""#, r#"joint = "slidr""#, 1)).unwrap();
    let model = TaskName::Cartpole.model().unwrap();
    match file.build(&model) {
        Err(Error::TaskFile { line, key, message, .. }) => {
            assert_eq!(line, 9, "the residual's line");
            assert_eq!(key, "cost[0].residual.joint");
            assert!(message.contains("slidr") && message.contains("slider") && message.contains("hinge"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_unknown_key_is_refused_when_read_and_a_bad_value_when_built() {
    let unknown = parsed(&CART.replace("weight = 1\n", "weight = 1\nwieght = 2\n"));
    match unknown {
        Err(Error::TaskFile { line, message, .. }) => {
            assert!(line == 12 && message.contains("wieght"), "{line}: {message}")
        }
        other => panic!("{other:?}"),
    }
    // a value of the right type but out of range is refused when the task is built
    let model = TaskName::Cartpole.model().unwrap();
    let negative = parsed(&CART.replace("frame_skip = 2", "frame_skip = -2")).unwrap().build(&model);
    match negative {
        Err(Error::TaskFile { line, key, .. }) => assert_eq!((line, key.as_str()), (4, "frame_skip")),
        other => panic!("{other:?}"),
    }
}

/// The cart asked to follow a gait's one "foot": up to 0.3 m at the middle of each swing.
fn cart_on_a_gait() -> String {
    CART.replace("target = 0.3\n", "target = { gait = \"hop\", quantity = \"height\", index = 0 }\n")
        + "\n[gait.hop]\ncadence = 1.0\nduty = 0.5\namplitude = 0.3\nphases = [0.25]\n"
}

#[test]
fn a_gait_target_asks_its_height_while_the_foot_swings_and_nothing_while_it_stands() {
    let model = TaskName::Cartpole.model().unwrap();
    let task = parsed(&cart_on_a_gait()).unwrap().build(&model).unwrap();
    let mut data = Data::new(&model).unwrap();
    task.reset(&mut data).unwrap();
    data.qpos_mut()[0] = 0.1;
    // the middle of the swing: the target is 0.3 m, the cost (0.1 - 0.3)^2
    data.set_time(0.25);
    assert!((task.state_cost(&data, &[0.0]) - 0.04).abs() < 1e-12, "{}", task.state_cost(&data, &[0.0]));
    // half a cycle later the foot stands: the term asks nothing, wherever the cart is
    data.set_time(0.75);
    assert_eq!(task.state_cost(&data, &[0.0]), 0.0);
}

#[test]
fn a_bad_gait_is_refused_at_its_line_and_key() {
    let model = TaskName::Cartpole.model().unwrap();
    let unknown = parsed(&cart_on_a_gait().replace("gait = \"hop\"", "gait = \"trot\"")).unwrap().build(&model);
    match unknown {
        Err(Error::TaskFile { line, key, message, .. }) => {
            assert_eq!((line, key.as_str()), (10, "cost[0].target.gait"));
            assert!(message.contains("trot") && message.contains("its gaits: hop"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    let duty = parsed(&cart_on_a_gait().replace("duty = 0.5", "duty = 0")).unwrap().build(&model);
    match duty {
        Err(Error::TaskFile { key, message, .. }) => {
            assert!(key == "gait.hop.duty" && message.contains("(0, 1]"), "{key}: {message}")
        }
        other => panic!("{other:?}"),
    }
    let phase = parsed(&cart_on_a_gait().replace("phases = [0.25]", "phases = [1.5]")).unwrap().build(&model);
    assert!(matches!(phase, Err(Error::TaskFile { ref key, .. }) if key == "gait.hop.phases"), "{phase:?}");
}
