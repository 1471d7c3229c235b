-- Migration 1: the initial schema of the EIHA Workbench study database.
-- Documented table by table in docs/schema.md. Times: *_at columns are
-- ISO 8601 UTC text, t_ms / *_ms columns are milliseconds on the trial's
-- session clock (0 = trial start), steps are 10 Hz frame indices from 0.

CREATE TABLE schema_migration (
  version INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  applied_at TEXT NOT NULL
);

CREATE TABLE trial (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  study TEXT NOT NULL DEFAULT '',
  participant TEXT NOT NULL DEFAULT '',
  condition TEXT NOT NULL DEFAULT '',
  parameters TEXT NOT NULL DEFAULT '{}',
  seed TEXT NOT NULL DEFAULT '0',
  sources TEXT NOT NULL DEFAULT '{}',
  started_at TEXT NOT NULL,
  ended_at TEXT,
  status TEXT NOT NULL DEFAULT 'running'
    CHECK (status IN ('running', 'complete', 'aborted', 'interrupted')),
  outcome TEXT,
  notes TEXT NOT NULL DEFAULT '',
  recorder_token TEXT,
  failure TEXT
);
CREATE INDEX trial_by_status ON trial(status);

CREATE TABLE sensor (
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  name TEXT NOT NULL,
  group_name TEXT NOT NULL DEFAULT '',
  lo REAL NOT NULL,
  hi REAL NOT NULL,
  bins INTEGER NOT NULL,
  PRIMARY KEY (trial_id, idx)
);

CREATE TABLE frame (
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  step INTEGER NOT NULL,
  t_ms INTEGER NOT NULL,
  raw BLOB NOT NULL,
  quantised BLOB NOT NULL,
  action TEXT NOT NULL,
  reward REAL NOT NULL,
  attention REAL NOT NULL,
  hide_score REAL NOT NULL,
  drum_score REAL NOT NULL,
  experience_id INTEGER,
  current_experience_id INTEGER,
  chosen_action TEXT,
  temperature REAL,
  PRIMARY KEY (trial_id, step)
);

CREATE TABLE neighbour (
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  step INTEGER NOT NULL,
  rank INTEGER NOT NULL,
  experience_id INTEGER NOT NULL,
  distance REAL NOT NULL,
  value REAL NOT NULL,
  mass INTEGER NOT NULL,
  PRIMARY KEY (trial_id, step, rank)
);

CREATE TABLE experience (
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  id INTEGER NOT NULL,
  created_step INTEGER NOT NULL,
  value REAL NOT NULL,
  value_step INTEGER NOT NULL,
  mass INTEGER NOT NULL DEFAULT 0,
  action_counts TEXT NOT NULL DEFAULT '{}',
  merged_into INTEGER,
  merged_at_step INTEGER,
  forgotten_at_step INTEGER,
  PRIMARY KEY (trial_id, id)
);

CREATE TABLE event (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  t_ms INTEGER NOT NULL,
  kind TEXT NOT NULL,
  value REAL NOT NULL DEFAULT 0,
  detail TEXT NOT NULL DEFAULT '{}'
);
CREATE INDEX event_by_trial_time ON event(trial_id, t_ms);

CREATE TABLE media (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  kind TEXT NOT NULL CHECK (kind IN ('robot_camera', 'scene_camera', 'audio')),
  path TEXT NOT NULL,
  mime_type TEXT NOT NULL DEFAULT '',
  width INTEGER,
  height INTEGER,
  nominal_fps REAL
);
CREATE INDEX media_by_trial ON media(trial_id);

CREATE TABLE media_frame (
  media_id INTEGER NOT NULL REFERENCES media(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  t_ms INTEGER NOT NULL,
  PRIMARY KEY (media_id, idx)
);

CREATE TABLE annotation (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  coder TEXT NOT NULL DEFAULT '',
  tier TEXT NOT NULL,
  label TEXT NOT NULL DEFAULT '',
  start_ms INTEGER NOT NULL,
  end_ms INTEGER NOT NULL,
  source TEXT NOT NULL DEFAULT 'manual' CHECK (source IN ('manual', 'proposed', 'imported')),
  created_at TEXT NOT NULL,
  modified_at TEXT NOT NULL,
  CHECK (end_ms >= start_ms)
);
CREATE INDEX annotation_by_trial ON annotation(trial_id, tier, start_ms);
