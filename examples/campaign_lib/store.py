"""Results as a Parquet dataset: a folder of part files, one per flushed
batch, each written to a hidden name and renamed, so an interrupted campaign
leaves only whole parts. The campaign file's text is kept beside them
(`_campaign.toml`): a resumed campaign must be the same campaign (the same
TOML data; comments may differ)."""

import os
import shutil
import tomllib

import pyarrow as pa
import pyarrow.parquet as pq

from .spec import OUTPUTS

BOOL_OUTPUTS = {"captured", "ring_closed"}


def schema(campaign):
    fields = [
        pa.field("run_id", pa.int64()),
        pa.field("study", pa.string()),
        pa.field("repeat", pa.int64()),
        pa.field("ok", pa.bool_()),
        pa.field("error", pa.string()),
        pa.field("scene_set", pa.string()),
    ]
    fields += [pa.field(n, variation_type(campaign, n)) for n in campaign.variation_names()]
    fields += [pa.field(o, pa.bool_() if o in BOOL_OUTPUTS else pa.float64()) for o in OUTPUTS if o in campaign.outputs]
    return pa.schema(fields)


def variation_type(campaign, name):
    """float64 for numbers, string if any value the variation can take is text."""
    values = []
    for s in campaign.studies:
        for v in s.variations:
            if v.name == name:
                values += list(v.arg) if isinstance(v.arg, tuple) else [v.arg]
    return pa.string() if any(isinstance(x, str) for x in values) else pa.float64()


class ResultStore:
    def __init__(self, folder, campaign, fresh=False):
        self.folder = str(folder)
        self.schema = schema(campaign)
        if fresh:
            shutil.rmtree(self.folder, ignore_errors=True)
        os.makedirs(self.folder, exist_ok=True)
        self._check_campaign(campaign.text)
        self.parts = len(self._part_files())

    def _check_campaign(self, text):
        kept = os.path.join(self.folder, "_campaign.toml")
        if not os.path.exists(kept):
            with open(kept, "w") as f:
                f.write(text)
        elif same_runs_doc(open(kept).read()) != same_runs_doc(text):
            raise SystemExit(f"{self.folder} holds the results of another version of this campaign: delete it or pass --fresh")

    def _part_files(self):
        return sorted(f for f in os.listdir(self.folder) if f.startswith("part-") and f.endswith(".parquet"))

    def done_ids(self):
        return set(self.table().column("run_id").to_pylist())

    def write(self, rows):
        if not rows:
            return
        table = pa.Table.from_pylist([self._cells(r) for r in rows], schema=self.schema)
        name = f"part-{self.parts:05d}.parquet"
        tmp = os.path.join(self.folder, f".{name}.tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, os.path.join(self.folder, name))
        self.parts += 1

    def _cells(self, row):
        return {f.name: cell(row.get(f.name), f.type) for f in self.schema}

    def table(self):
        """Every stored row, by run id."""
        files = [os.path.join(self.folder, f) for f in self._part_files()]
        if not files:
            return self.schema.empty_table()
        t = pa.concat_tables(pq.read_table(f, schema=self.schema) for f in files)
        return t.sort_by("run_id")


def same_runs_doc(text):
    """What fixes the runs: the campaign's data, not its comments or description."""
    doc = tomllib.loads(text)
    doc.pop("description", None)
    return doc


def cell(value, type_):
    if value is None:
        return None
    if type_ == pa.float64():
        return float(value)
    if type_ == pa.string():
        return str(value)
    return value
