-- Migration 2: coding trial videos by hand (Code mode) and importing coded
-- events. Adds the coding scheme of each study, the coders, external videos
-- linked to a trial and the provenance of imported files; rebuilds
-- `annotation` (SQLite cannot change a CHECK constraint in place) with a
-- comment, the source 'proposed-accepted' and the import it came from.
-- Documented in docs/schema.md.

CREATE TABLE coding_code (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  study TEXT NOT NULL DEFAULT '',
  key TEXT NOT NULL DEFAULT '',
  name TEXT NOT NULL CHECK (name <> ''),
  colour TEXT NOT NULL DEFAULT '#808080'
    CHECK (length(colour) = 7 AND colour GLOB '#[0-9a-fA-F][0-9a-fA-F][0-9a-fA-F][0-9a-fA-F][0-9a-fA-F][0-9a-fA-F]'),
  kind TEXT NOT NULL DEFAULT 'state' CHECK (kind IN ('state', 'point')),
  position INTEGER NOT NULL DEFAULT 0,
  UNIQUE (study, name)
);
CREATE UNIQUE INDEX coding_code_by_key ON coding_code(study, key) WHERE key <> '';

CREATE TABLE coder (
  name TEXT PRIMARY KEY CHECK (name <> ''),
  created_at TEXT NOT NULL
);

CREATE TABLE video_link (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  path TEXT NOT NULL CHECK (path <> ''),
  offset_ms INTEGER NOT NULL DEFAULT 0,
  label TEXT NOT NULL DEFAULT ''
);
CREATE INDEX video_link_by_trial ON video_link(trial_id);

CREATE TABLE annotation_import (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  format TEXT NOT NULL,
  source_path TEXT NOT NULL,
  content_sha256 TEXT NOT NULL,
  imported_at TEXT NOT NULL,
  annotations INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX annotation_import_by_trial ON annotation_import(trial_id, content_sha256);

CREATE TABLE annotation_v2 (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  trial_id INTEGER NOT NULL REFERENCES trial(id) ON DELETE CASCADE,
  coder TEXT NOT NULL DEFAULT '',
  tier TEXT NOT NULL,
  label TEXT NOT NULL DEFAULT '',
  start_ms INTEGER NOT NULL,
  end_ms INTEGER NOT NULL,
  comment TEXT NOT NULL DEFAULT '',
  source TEXT NOT NULL DEFAULT 'manual'
    CHECK (source IN ('manual', 'proposed', 'proposed-accepted', 'imported')),
  import_id INTEGER REFERENCES annotation_import(id) ON DELETE CASCADE,
  created_at TEXT NOT NULL,
  modified_at TEXT NOT NULL,
  CHECK (end_ms >= start_ms)
);
INSERT INTO annotation_v2(id, trial_id, coder, tier, label, start_ms, end_ms, source, created_at, modified_at)
  SELECT id, trial_id, coder, tier, label, start_ms, end_ms, source, created_at, modified_at FROM annotation;
DROP TABLE annotation;
ALTER TABLE annotation_v2 RENAME TO annotation;
CREATE INDEX annotation_by_trial ON annotation(trial_id, tier, start_ms);
CREATE INDEX annotation_by_trial_coder ON annotation(trial_id, coder, start_ms);
CREATE INDEX annotation_by_import ON annotation(import_id);
