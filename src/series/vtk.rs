//! A ParaView time series: one `.pvd` collection and, per frame, three
//! `.vtu` files (VTK XML unstructured grids, ASCII): `net` (knots and
//! attachment points, threads as lines), `bodies` (each box a hexahedron)
//! and `contacts` (points with their force). A minimal writer of VTK's XML
//! format: the three grids need nothing more, and the tests read the files
//! back with meshio.

use super::Frame;
use crate::math::number_text;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

const PVD_HEAD: &str = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
const PVD_TAIL: &str = "</Collection>\n</VTKFile>\n";
const VTK_VERTEX: u8 = 1;
const VTK_LINE: u8 = 3;
const VTK_HEXAHEDRON: u8 = 12;

/// The collection file's name in the series directory.
pub const COLLECTION: &str = "tethernet.pvd";

/// A series being written: each [`Series::write`] adds a frame's files and
/// its entries to the collection, which stays a complete file after every
/// frame (an interrupted run leaves a readable series).
#[derive(Debug)]
pub struct Series {
    dir: PathBuf,
    pvd: File,
    /// Where the collection's closing tags start.
    tail_at: u64,
    frames: usize,
}

/// An I/O error naming the file.
fn io_error(path: &Path, e: std::io::Error) -> String {
    format!("{}: {e}", path.display())
}

impl Series {
    /// Start a series in `dir` (created if absent; an earlier series there is replaced).
    pub fn create(dir: &Path) -> Result<Self, String> {
        std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
        let path = dir.join(COLLECTION);
        let mut pvd = File::create(&path).map_err(|e| io_error(&path, e))?;
        pvd.write_all(format!("{PVD_HEAD}{PVD_TAIL}").as_bytes())
            .map_err(|e| io_error(&path, e))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            pvd,
            tail_at: PVD_HEAD.len() as u64,
            frames: 0,
        })
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Write `frame`'s three grids and list them in the collection.
    pub fn write(&mut self, frame: &Frame) -> Result<(), String> {
        let k = self.frames;
        let mut entries = String::new();
        for (part, (name, text)) in [
            ("net", net_grid(frame)),
            ("bodies", bodies_grid(frame)),
            ("contacts", contacts_grid(frame)),
        ]
        .into_iter()
        .enumerate()
        {
            let file = format!("{name}_{k:06}.vtu");
            let path = self.dir.join(&file);
            std::fs::write(&path, text).map_err(|e| io_error(&path, e))?;
            let _ = writeln!(
                entries,
                "<DataSet timestep=\"{}\" group=\"\" part=\"{part}\" name=\"{name}\" file=\"{file}\"/>",
                number_text(frame.t_s)
            );
        }
        let path = self.dir.join(COLLECTION);
        self.pvd
            .seek(SeekFrom::Start(self.tail_at))
            .and_then(|_| self.pvd.write_all(entries.as_bytes()))
            .and_then(|_| self.pvd.write_all(PVD_TAIL.as_bytes()))
            .and_then(|_| self.pvd.flush())
            .map_err(|e| io_error(&path, e))?;
        self.tail_at += entries.len() as u64;
        self.frames += 1;
        Ok(())
    }
}

/// One grid being assembled: points, cells of one type, data arrays.
struct Grid {
    points: Vec<[f64; 3]>,
    connectivity: Vec<u32>,
    per_cell: usize,
    cell_type: u8,
    point_data: String,
    cell_data: String,
}

impl Grid {
    fn new(points: Vec<[f64; 3]>, cell_type: u8, per_cell: usize, connectivity: Vec<u32>) -> Self {
        Self {
            points,
            connectivity,
            per_cell,
            cell_type,
            point_data: String::new(),
            cell_data: String::new(),
        }
    }

    fn cells(&self) -> usize {
        self.connectivity.len() / self.per_cell
    }

    fn text(&self) -> String {
        let (np, nc) = (self.points.len(), self.cells());
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n",
        );
        let _ = writeln!(s, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">");
        let _ = write!(s, "<PointData>\n{}</PointData>\n", self.point_data);
        let _ = write!(s, "<CellData>\n{}</CellData>\n", self.cell_data);
        s += "<Points>\n";
        s += &vectors("points", &self.points);
        s += "</Points>\n<Cells>\n";
        s += &array("Int64", "connectivity", 1, self.connectivity.iter());
        let offsets = (1..=nc).map(|c| c * self.per_cell);
        s += &array("Int64", "offsets", 1, offsets);
        s += &array("UInt8", "types", 1, std::iter::repeat_n(self.cell_type, nc));
        s += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
        s
    }
}

/// A `DataArray` of `values` (already flattened), ASCII.
fn array<T: std::fmt::Display>(
    ty: &str,
    name: &str,
    components: usize,
    values: impl Iterator<Item = T>,
) -> String {
    let mut s = format!(
        "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{components}\" format=\"ascii\">\n"
    );
    for (k, v) in values.enumerate() {
        let sep = if k > 0 && k % 12 == 0 { "\n" } else { " " };
        let _ = write!(s, "{}{v}", if k == 0 { "" } else { sep });
    }
    s += "\n</DataArray>\n";
    s
}

fn vectors(name: &str, v: &[[f64; 3]]) -> String {
    array(
        "Float64",
        name,
        3,
        v.iter().flatten().map(|x| number_text(*x)),
    )
}

fn scalars(name: &str, v: &[f64]) -> String {
    array("Float64", name, 1, v.iter().map(|x| number_text(*x)))
}

fn net_grid(f: &Frame) -> String {
    let mut g = Grid::new(f.r_m.clone(), VTK_LINE, 2, f.segments.concat());
    g.point_data = vectors("velocity_m_s", &f.v_m_s) + &scalars("mass_kg", &f.mass_kg);
    g.cell_data = scalars("tension_n", &f.tension_n)
        + &scalars("strain", &f.strain)
        + &array("UInt8", "class", 1, f.class.iter())
        + &array("UInt8", "slack", 1, f.slack.iter());
    g.text()
}

fn bodies_grid(f: &Frame) -> String {
    let points: Vec<[f64; 3]> = f.box_corners_m.iter().flatten().copied().collect();
    let connectivity = (0..points.len() as u32).collect();
    let mut g = Grid::new(points, VTK_HEXAHEDRON, 8, connectivity);
    g.cell_data = array("UInt32", "body_id", 1, f.box_body.iter());
    g.text()
}

fn contacts_grid(f: &Frame) -> String {
    let connectivity = (0..f.contact_r_m.len() as u32).collect();
    let mut g = Grid::new(f.contact_r_m.clone(), VTK_VERTEX, 1, connectivity);
    g.point_data = vectors("force_n", &f.contact_force_n);
    g.text()
}
