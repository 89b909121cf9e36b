//! Accepted tasks: a bounded, ordered history persisted as one JSON file per task, written
//! atomically, so a restarted node serves every task it had accepted.
use std::collections::VecDeque;
use std::path::{Path, PathBuf};

use fhrc_msgs::msg::ModelledTask;

/// Why the store could not read or write.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// A file-system operation failed.
    #[error("{action} {path}: {reason}")]
    Io {
        action: &'static str,
        path: PathBuf,
        reason: String,
    },
}

/// One stored task and its sequence number.
#[derive(Debug, Clone)]
pub struct StoredTask {
    /// Acceptance order, from 1.
    pub sequence: u64,
    /// The modelled task.
    pub task: ModelledTask,
}

/// The bounded task history.
#[derive(Debug)]
pub struct TaskStore {
    dir: PathBuf,
    capacity: usize,
    tasks: VecDeque<StoredTask>,
    last_sequence: u64,
}

impl TaskStore {
    /// Opens (creating it if needed) the store in `dir` and loads what it holds. Files that cannot
    /// be parsed are reported in the returned warnings and skipped, never deleted.
    pub fn open(dir: &Path, capacity: usize) -> Result<(Self, Vec<String>), StoreError> {
        std::fs::create_dir_all(dir).map_err(|e| io_error("create", dir, e))?;
        let mut warnings = Vec::new();
        let mut tasks = Vec::new();
        for path in task_files(dir)? {
            match read_task(&path) {
                Ok(task) => tasks.push(task),
                Err(reason) => warnings.push(format!("skipped {}: {reason}", path.display())),
            }
        }
        tasks.sort_by_key(|t| t.sequence);
        let last_sequence = tasks.last().map_or(0, |t| t.sequence);
        let mut store = Self {
            dir: dir.to_path_buf(),
            capacity: capacity.max(1),
            tasks: tasks.into(),
            last_sequence,
        };
        store.evict_overflow()?;
        Ok((store, warnings))
    }

    /// The next sequence number (used for generated ids).
    pub fn next_sequence(&self) -> u64 {
        self.last_sequence + 1
    }

    /// Whether a task with this id is held.
    pub fn contains(&self, id: &str) -> bool {
        self.get(id).is_some()
    }

    /// The task with this id.
    pub fn get(&self, id: &str) -> Option<&ModelledTask> {
        self.tasks.iter().find(|t| t.task.id == id).map(|t| &t.task)
    }

    /// Every task, oldest first.
    pub fn tasks(&self) -> impl Iterator<Item = &ModelledTask> {
        self.tasks.iter().map(|t| &t.task)
    }

    /// Persists and holds `task`, evicting the oldest beyond the capacity.
    pub fn insert(&mut self, task: ModelledTask) -> Result<(), StoreError> {
        let stored = StoredTask {
            sequence: self.next_sequence(),
            task,
        };
        write_task(&self.dir, &stored)?;
        self.last_sequence = stored.sequence;
        self.tasks.push_back(stored);
        self.evict_overflow()
    }

    fn evict_overflow(&mut self) -> Result<(), StoreError> {
        while self.tasks.len() > self.capacity {
            if let Some(old) = self.tasks.pop_front() {
                let path = task_path(&self.dir, &old);
                std::fs::remove_file(&path).map_err(|e| io_error("remove", &path, e))?;
            }
        }
        Ok(())
    }
}

fn task_files(dir: &Path) -> Result<Vec<PathBuf>, StoreError> {
    let entries = std::fs::read_dir(dir).map_err(|e| io_error("list", dir, e))?;
    Ok(entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect())
}

fn task_path(dir: &Path, stored: &StoredTask) -> PathBuf {
    dir.join(format!("{:010}_{}.json", stored.sequence, stored.task.id))
}

fn read_task(path: &Path) -> Result<StoredTask, String> {
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or_default();
    let sequence = stem
        .split_once('_')
        .and_then(|(n, _)| n.parse().ok())
        .ok_or("no sequence number in the name")?;
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let task = serde_json::from_str(&text).map_err(|e| e.to_string())?;
    Ok(StoredTask { sequence, task })
}

fn write_task(dir: &Path, stored: &StoredTask) -> Result<(), StoreError> {
    let path = task_path(dir, stored);
    let temporary = path.with_extension("json.tmp");
    let text =
        serde_json::to_string_pretty(&stored.task).map_err(|e| io_error("encode", &path, e))?;
    std::fs::write(&temporary, text).map_err(|e| io_error("write", &temporary, e))?;
    std::fs::rename(&temporary, &path).map_err(|e| io_error("rename", &path, e))
}

fn io_error(action: &'static str, path: &Path, error: impl std::fmt::Display) -> StoreError {
    StoreError::Io {
        action,
        path: path.to_path_buf(),
        reason: error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn task(id: &str) -> ModelledTask {
        ModelledTask {
            id: id.to_string(),
            ..Default::default()
        }
    }

    #[test]
    fn reopened_store_serves_the_tasks_it_held() {
        let dir = tempfile::tempdir().unwrap();
        let (mut store, _) = TaskStore::open(dir.path(), 10).unwrap();
        store.insert(task("a")).unwrap();
        store.insert(task("b")).unwrap();
        let (reopened, warnings) = TaskStore::open(dir.path(), 10).unwrap();
        assert!(warnings.is_empty());
        assert_eq!(
            reopened.tasks().map(|t| t.id.as_str()).collect::<Vec<_>>(),
            ["a", "b"]
        );
        assert_eq!(reopened.next_sequence(), 3);
    }

    #[test]
    fn history_beyond_capacity_evicts_the_oldest_on_disk_too() {
        let dir = tempfile::tempdir().unwrap();
        let (mut store, _) = TaskStore::open(dir.path(), 2).unwrap();
        for id in ["a", "b", "c"] {
            store.insert(task(id)).unwrap();
        }
        assert!(!store.contains("a"));
        let (reopened, _) = TaskStore::open(dir.path(), 2).unwrap();
        assert_eq!(reopened.tasks().count(), 2);
    }

    #[test]
    fn corrupt_file_is_skipped_with_a_warning() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("0000000001_x.json"), "{not json").unwrap();
        let (store, warnings) = TaskStore::open(dir.path(), 10).unwrap();
        assert_eq!(store.tasks().count(), 0);
        assert_eq!(warnings.len(), 1);
    }
}
