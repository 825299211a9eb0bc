//! URDF import: a URDF file → the serial chain from its root link to a tip link.
//!
//! urdf-rs parses the XML; this module checks what it does not (one root, no
//! cycle, no link the child of two joints, finite numbers, limits in order),
//! walks the path root → tip folding every fixed joint into the next moving
//! joint's origin, and resolves (without reading) the mesh file names.
//!
//! Transforms are ROS's: a child frame is its parent frame ·
//! Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll); a revolute joint then turns by q
//! about its axis, a prismatic one slides by q along it.

use super::Frame;
use crate::suggest::closest;
use nalgebra::{Rotation3, Translation3, Unit, Vector3};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

/// The largest URDF file read, in bytes: a robot description with meshes in
/// separate files is a few hundred kilobytes at most.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// The most moving joints a chain may have.
pub const MAX_MOVING_JOINTS: usize = 64;

/// The deepest XML element nesting accepted. A URDF needs 5
/// (robot/link/collision/geometry/mesh); urdf-rs's XML stage recurses once per
/// level, overflowing the stack near 30 000 levels and taking quadratic time
/// before that (0.23 s for 10 000), so deeper files are refused before it runs.
pub const MAX_XML_DEPTH: usize = 64;

/// The most XML elements accepted. urdf-rs takes about 13 µs and 1.2 kB per
/// element (a 16 MiB file of 730 000 empty links: 9.5 s, 860 MB); a robot
/// needs a few thousand (a link with its visual, collision and inertial is
/// about 15), so this bounds the parse at about 1.3 s.
pub const MAX_XML_ELEMENTS: usize = 100_000;

/// The most names an error lists before "and N more".
const MAX_LISTED: usize = 10;

/// The serial chain from the root link to the tip link.
#[derive(Clone, Debug)]
pub struct Chain {
    pub root: String,
    pub tip: String,
    /// The moving joints, root → tip.
    pub joints: Vec<ChainJoint>,
    /// The fixed transform from the last moving joint's frame (after its
    /// motion; the root link if there is none) to the tip link's frame.
    pub flange: Frame,
    /// Every geometry of every link on the chain, collision and visual.
    pub meshes: Vec<LinkMesh>,
}

/// One moving joint of a chain.
#[derive(Clone, Debug)]
pub struct ChainJoint {
    pub name: String,
    pub kind: Kind,
    /// The fixed transform from the previous moving joint's frame (after its
    /// motion; the root link for the first) to this joint's frame: the product
    /// of the origins of every fixed joint in between and this joint's own.
    pub origin: Frame,
    /// The axis in the joint frame, normalised.
    pub axis: Unit<Vector3<f64>>,
    /// Position limits (rad or m); `None` for `continuous` (and for a URDF 1.2
    /// joint that gives neither bound).
    pub limits: Option<(f64, f64)>,
    /// URDF's `velocity` limit (rad/s or m/s), if given, finite and > 0.
    pub velocity: Option<f64>,
    /// URDF's `effort` limit (N·m or N), if given, finite and > 0.
    pub effort: Option<f64>,
}

/// How a joint moves: URDF's `revolute` and `continuous` turn about their
/// axis, `prismatic` slides along it.
pub use crate::base::JointKind as Kind;

/// A geometry of a link on the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkMesh {
    pub link: String,
    /// The moving joint the link moves with: `None` = fixed to the root
    /// (before the first joint), `Some(i)` = after `joints[i]`.
    pub after: Option<usize>,
    /// The geometry's pose in that joint's frame (link frame × the
    /// visual/collision origin).
    pub origin: Frame,
    pub geometry: Geometry,
    pub role: Role,
}

/// A URDF geometry, in metres.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A mesh file, resolved to a path that exists (not read).
    Mesh {
        path: PathBuf,
        scale: [f64; 3],
    },
    Box {
        size: [f64; 3],
    },
    /// Along the z axis, centred on the origin.
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// Along the z axis, `length` between the centres of its end caps.
    Capsule {
        radius: f64,
        length: f64,
    },
}

/// Whether a geometry is for collision checking or for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Collision,
    Visual,
}

/// Why a URDF file gives no chain.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UrdfError {
    #[error("cannot read `{}`: {message}", path.display())]
    Read { path: PathBuf, message: String },
    #[error("the URDF is {bytes} bytes, over the limit of {MAX_FILE_BYTES} (16 MiB)")]
    TooLarge { bytes: u64 },
    #[error("the URDF is not UTF-8 text: invalid byte at offset {offset}")]
    NotUtf8 { offset: usize },
    #[error("the URDF's XML nests elements more than {MAX_XML_DEPTH} deep")]
    TooDeep,
    #[error("the URDF has more than {MAX_XML_ELEMENTS} XML elements")]
    TooManyElements,
    #[error("the URDF does not parse: {message}")]
    Xml { message: String },
    #[error("the URDF declares no link")]
    NoLinks,
    #[error("link `{0}` is declared twice")]
    DuplicateLink(String),
    #[error("joint `{0}` is declared twice")]
    DuplicateJoint(String),
    #[error("joint `{joint}` names {end} link `{link}`, which is not declared")]
    UndeclaredLink {
        joint: String,
        link: String,
        end: &'static str,
    },
    #[error("link `{link}` is the child of two joints, `{first}` and `{second}`")]
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    #[error("the joints form a cycle: {}", links.join(" → "))]
    Cycle { links: Vec<String> },
    #[error("the URDF has {count} roots (links that are no joint's child): {}", listed(roots, *count))]
    SeveralRoots { roots: Vec<String>, count: usize },
    #[error("the URDF has {count} leaf links, so the chain's tip is ambiguous: {}", listed(leaves, *count))]
    SeveralLeaves { leaves: Vec<String>, count: usize },
    #[error("the URDF has no link `{tip}`")]
    UnknownTip {
        tip: String,
        suggestion: Option<String>,
    },
    #[error(
        "joint `{joint}` on the chain is `{kind}`; a chain's joints are revolute, continuous, prismatic or fixed"
    )]
    UnsupportedJoint { joint: String, kind: &'static str },
    #[error("joint `{joint}` on the chain mimics joint `{of}`, which a chain cannot model")]
    Mimic { joint: String, of: String },
    #[error("joint `{joint}` is {kind} but has no <limit> (or an all-zero one)")]
    MissingLimits { joint: String, kind: &'static str },
    #[error("{what} is not finite: {value}")]
    NotFinite { what: String, value: String },
    #[error("joint `{joint}` has a zero axis")]
    ZeroAxis { joint: String },
    #[error("joint `{joint}`'s lower limit {lower} is above its upper limit {upper}")]
    LimitsReversed {
        joint: String,
        lower: f64,
        upper: f64,
    },
    #[error(
        "the chain `{root}` → `{tip}` has {count} moving joints, more than {MAX_MOVING_JOINTS}"
    )]
    TooManyJoints {
        root: String,
        tip: String,
        count: usize,
    },
    #[error("link `{link}`: {message}")]
    BadGeometry { link: String, message: String },
    #[error("link `{link}`: mesh `{uri}` is neither a `package://` or `file://` URI nor a path")]
    UnsupportedUri { link: String, uri: String },
    #[error("link `{link}`: package `{package}` of mesh `{uri}` not found")]
    PackageNotFound {
        link: String,
        uri: String,
        package: String,
        searched: Vec<PathBuf>,
    },
    #[error("link `{link}`: mesh `{uri}` does not exist at `{}`", path.display())]
    MeshMissing {
        link: String,
        uri: String,
        path: PathBuf,
    },
}

impl UrdfError {
    /// What to do about it.
    pub fn help(&self) -> String {
        use UrdfError::*;
        match self {
            Read { .. } => "check the path and that the file is readable".into(),
            TooLarge { .. } => "a URDF with its meshes in separate files is far smaller: check that this is the robot's URDF".into(),
            NotUtf8 { .. } => "save the file as UTF-8".into(),
            TooDeep => "a URDF nests 5 elements deep (robot, link, collision, geometry, mesh): check the file".into(),
            TooManyElements => "a robot's URDF has a few thousand elements: check that this is one robot's URDF".into(),
            Xml { .. } => "fix the XML; `check_urdf FILE` (ROS) reports the same problems".into(),
            NoLinks => "a URDF describes a robot as <link> elements joined by <joint> elements".into(),
            DuplicateLink(_) | DuplicateJoint(_) => "give each link and each joint its own name".into(),
            UndeclaredLink { .. } => "declare the link with <link name=\"…\"/> or correct the joint's link name".into(),
            TwoParents { .. } => "a URDF is a tree: each link hangs from at most one joint".into(),
            Cycle { .. } => "a URDF is a tree: remove one of the joints of the cycle".into(),
            SeveralRoots { .. } => "join the roots with fixed joints so that one link is the base of all".into(),
            SeveralLeaves { .. } => "say which link is the tool flange: `tip LINK` in the robot's block".into(),
            UnknownTip { suggestion: Some(s), .. } => format!("did you mean `{s}`?"),
            UnknownTip { .. } => "`tip` names a link of the URDF: the tool flange, such as `tool0`".into(),
            UnsupportedJoint { .. } => "make the joint fixed, or choose a tip whose chain does not pass it".into(),
            Mimic { .. } => "make the joint fixed, or choose a tip whose chain does not pass it".into(),
            MissingLimits { .. } => "give the joint <limit lower=\"…\" upper=\"…\" effort=\"…\" velocity=\"…\"/>, or make it continuous".into(),
            NotFinite { .. } => "write a number (NaN and infinity are not positions)".into(),
            ZeroAxis { .. } => "give the joint <axis xyz=\"…\"/> with a non-zero direction".into(),
            LimitsReversed { .. } => "swap the two limits".into(),
            TooManyJoints { .. } => "choose a tip nearer the root".into(),
            BadGeometry { .. } => "sizes and radii are non-negative numbers, scales finite".into(),
            UnsupportedUri { .. } => "write `package://PACKAGE/PATH`, `file:///PATH` or a path relative to the URDF".into(),
            PackageNotFound { searched, .. } => format!(
                "looked in the directories above the URDF and in {}; add the directory holding the package with `--package-path DIR` or ROS_PACKAGE_PATH",
                if searched.is_empty() { "no package path (none given)".to_string() } else { paths(searched) }
            ),
            MeshMissing { .. } => "check the file name; meshes are resolved against the URDF's directory".into(),
        }
    }
}

/// Up to [`MAX_LISTED`] names, then how many more there are of `count`.
fn listed(names: &[String], count: usize) -> String {
    // A name is cut at 64 characters: a hostile file's are megabytes long.
    let shown: Vec<String> = names
        .iter()
        .take(MAX_LISTED)
        .map(|n| format!("`{}`", shortened(n, 64)))
        .collect();
    let more = count.saturating_sub(shown.len());
    if more > 0 {
        format!("{} and {more} more", shown.join(", "))
    } else {
        shown.join(", ")
    }
}

fn paths(list: &[PathBuf]) -> String {
    let shown: Vec<String> = list.iter().map(|p| format!("`{}`", p.display())).collect();
    shown.join(", ")
}

type Result<T> = std::result::Result<T, UrdfError>;

/// Read the URDF file at `path` and build the chain from its root to `tip`
/// (by default the only leaf link). Meshes resolve against the file's
/// directory; `package://P/…` against the nearest directory above it named P,
/// else the first of `packages` that holds a directory P.
pub fn load(path: &Path, tip: Option<&str>, packages: &[PathBuf]) -> Result<Chain> {
    let text = read_text(path)?;
    let base = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    parse(&text, base, tip, packages)
}

/// The text of a file, refused before reading when over [`MAX_FILE_BYTES`].
fn read_text(path: &Path) -> Result<String> {
    let read_error = |e: std::io::Error| UrdfError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let buf = crate::io::read_bounded(path, MAX_FILE_BYTES).map_err(|e| match e {
        crate::io::Unread::Io(e) => read_error(e),
        crate::io::Unread::NotRegular => {
            read_error(std::io::Error::other("it is not a regular file"))
        }
        crate::io::Unread::TooLarge(bytes) => UrdfError::TooLarge { bytes },
    })?;
    String::from_utf8(buf).map_err(|e| UrdfError::NotUtf8 {
        offset: e.utf8_error().valid_up_to(),
    })
}

/// Build the chain from URDF text; `base_dir` is the directory that relative
/// mesh paths resolve against (the URDF file's).
pub fn parse(
    text: &str,
    base_dir: &Path,
    tip: Option<&str>,
    packages: &[PathBuf],
) -> Result<Chain> {
    let robot = read_robot(text)?;
    let tree = Tree::new(&robot)?;
    let tip = tree.tip(tip)?;
    let path = tree.path_to(tip);
    let resolver = Resolver { base_dir, packages };
    build_chain(&robot, &tree, &path, tip, &resolver)
}

/// urdf-rs's model of the text, after the bounds it does not enforce.
fn read_robot(text: &str) -> Result<urdf_rs::Robot> {
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(UrdfError::TooLarge {
            bytes: text.len() as u64,
        });
    }
    // The XML reader below takes a byte-order mark for text before the root.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    check_xml_shape(text)?;
    urdf_rs::read_from_string(text).map_err(|e| UrdfError::Xml {
        message: shortened(&e.to_string(), 300),
    })
}

/// At most `max` characters of a message (urdf-rs quotes whole values).
fn shortened(message: &str, max: usize) -> String {
    match message.char_indices().nth(max) {
        Some((cut, _)) => format!("{}…", &message[..cut]),
        None => message.to_string(),
    }
}

/// The XML's nesting depth and element count within their bounds: a scan of
/// the tags that skips comments, CDATA, declarations and quoted attribute
/// values, as an XML reader does.
fn check_xml_shape(text: &str) -> Result<()> {
    let bytes = text.as_bytes();
    let (mut i, mut depth, mut elements) = (0, 0usize, 0usize);
    while let Some(offset) = bytes[i..].iter().position(|&b| b == b'<') {
        let start = i + offset;
        let rest = &text[start..];
        let skip_to = |end: &str| {
            rest.find(end)
                .map_or(bytes.len(), |e| start + e + end.len())
        };
        i = if rest.starts_with("<!--") {
            skip_to("-->")
        } else if rest.starts_with("<![CDATA[") {
            skip_to("]]>")
        } else if rest.starts_with("<?") {
            skip_to("?>")
        } else if rest.starts_with("<!") {
            skip_to(">")
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            tag_end(bytes, start + 1)
        } else {
            let end = tag_end(bytes, start + 1);
            elements += 1;
            if elements > MAX_XML_ELEMENTS {
                return Err(UrdfError::TooManyElements);
            }
            // Not self-closing (`<a/>`): the elements after it are inside it.
            if bytes.get(end.wrapping_sub(2)) != Some(&b'/') {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return Err(UrdfError::TooDeep);
                }
            }
            end
        };
    }
    Ok(())
}

/// The index just past the `>` closing a tag that starts before `from`,
/// stepping over quoted attribute values (which may hold `>`).
fn tag_end(bytes: &[u8], mut from: usize) -> usize {
    let mut quote = None;
    while let Some(&b) = bytes.get(from) {
        from += 1;
        match (quote, b) {
            (None, b'"' | b'\'') => quote = Some(b),
            (Some(q), _) if q == b => quote = None,
            (None, b'>') => return from,
            _ => {}
        }
    }
    from
}

/// The links and joints as a tree, checked.
struct Tree<'r> {
    robot: &'r urdf_rs::Robot,
    index: HashMap<&'r str, usize>,
    /// Per link, the joint whose child it is.
    parent: Vec<Option<usize>>,
    /// Per link, whether it is some joint's parent.
    has_child: Vec<bool>,
    root: usize,
}

impl<'r> Tree<'r> {
    fn new(robot: &'r urdf_rs::Robot) -> Result<Tree<'r>> {
        if robot.links.is_empty() {
            return Err(UrdfError::NoLinks);
        }
        let mut index = HashMap::new();
        for (i, link) in robot.links.iter().enumerate() {
            if index.insert(link.name.as_str(), i).is_some() {
                return Err(UrdfError::DuplicateLink(link.name.clone()));
            }
        }
        let mut seen = HashSet::new();
        if let Some(j) = robot.joints.iter().find(|j| !seen.insert(j.name.as_str())) {
            return Err(UrdfError::DuplicateJoint(j.name.clone()));
        }
        let mut tree = Tree {
            robot,
            index,
            parent: vec![None; robot.links.len()],
            has_child: vec![false; robot.links.len()],
            root: 0,
        };
        tree.connect()?;
        tree.check_cycles()?;
        tree.root = tree.only_root()?;
        Ok(tree)
    }

    fn link(&self, joint: &urdf_rs::Joint, end: &'static str) -> Result<usize> {
        let name = if end == "parent" {
            &joint.parent.link
        } else {
            &joint.child.link
        };
        self.index
            .get(name.as_str())
            .copied()
            .ok_or_else(|| UrdfError::UndeclaredLink {
                joint: joint.name.clone(),
                link: name.clone(),
                end,
            })
    }

    /// Record each joint as its child's parent and its parent's child.
    fn connect(&mut self) -> Result<()> {
        for (j, joint) in self.robot.joints.iter().enumerate() {
            let parent = self.link(joint, "parent")?;
            let child = self.link(joint, "child")?;
            if let Some(first) = self.parent[child] {
                return Err(UrdfError::TwoParents {
                    link: joint.child.link.clone(),
                    first: self.robot.joints[first].name.clone(),
                    second: joint.name.clone(),
                });
            }
            self.parent[child] = Some(j);
            self.has_child[parent] = true;
        }
        Ok(())
    }

    fn parent_link(&self, link: usize) -> Option<usize> {
        let joint = &self.robot.joints[self.parent[link]?];
        self.index.get(joint.parent.link.as_str()).copied()
    }

    /// Every link reaches a root going up: else the links on the way repeat.
    fn check_cycles(&self) -> Result<()> {
        // 0: not seen, 1: on the current walk up, 2: reaches a root.
        let mut state = vec![0u8; self.parent.len()];
        for start in 0..self.parent.len() {
            let mut walk = Vec::new();
            let mut link = Some(start);
            while let Some(l) = link.filter(|&l| state[l] != 2) {
                if state[l] == 1 {
                    let at = walk.iter().position(|&w| w == l).unwrap_or(0);
                    let mut links: Vec<String> =
                        walk[at..].iter().rev().map(|&w| self.name(w)).collect();
                    links.push(self.name(l));
                    return Err(UrdfError::Cycle { links });
                }
                state[l] = 1;
                walk.push(l);
                link = self.parent_link(l);
            }
            walk.iter().for_each(|&w| state[w] = 2);
        }
        Ok(())
    }

    fn only_root(&self) -> Result<usize> {
        let roots: Vec<usize> = (0..self.parent.len())
            .filter(|&l| self.parent[l].is_none())
            .collect();
        match roots[..] {
            [root] => Ok(root),
            _ => {
                let mut names: Vec<String> = roots.iter().map(|&l| self.name(l)).collect();
                names.sort();
                names.truncate(MAX_LISTED);
                Err(UrdfError::SeveralRoots {
                    roots: names,
                    count: roots.len(),
                })
            }
        }
    }

    fn name(&self, link: usize) -> String {
        self.robot.links[link].name.clone()
    }

    /// The tip link: the one named, else the only leaf.
    fn tip(&self, tip: Option<&str>) -> Result<usize> {
        let links = &self.robot.links;
        if let Some(tip) = tip {
            return self
                .index
                .get(tip)
                .copied()
                .ok_or_else(|| UrdfError::UnknownTip {
                    tip: tip.to_string(),
                    suggestion: closest(tip, links.iter().map(|l| l.name.as_str()))
                        .map(str::to_string),
                });
        }
        let leaves: Vec<usize> = (0..links.len()).filter(|&l| !self.has_child[l]).collect();
        match leaves[..] {
            [leaf] => Ok(leaf),
            _ => {
                let mut names: Vec<String> = leaves.iter().map(|&l| self.name(l)).collect();
                names.sort();
                names.truncate(MAX_LISTED);
                Err(UrdfError::SeveralLeaves {
                    leaves: names,
                    count: leaves.len(),
                })
            }
        }
    }

    /// The joints from the root to `tip`, in order.
    fn path_to(&self, tip: usize) -> Vec<usize> {
        let mut path = Vec::new();
        let mut link = tip;
        // No cycle (checked): the walk up ends at the root within a link count.
        while let (Some(joint), true) = (self.parent[link], path.len() < self.parent.len()) {
            path.push(joint);
            match self.parent_link(link) {
                Some(up) => link = up,
                None => break,
            }
        }
        path.reverse();
        path
    }
}

/// Fold the path's joints into moving joints, fixed transforms and meshes.
fn build_chain(
    robot: &urdf_rs::Robot,
    tree: &Tree,
    path: &[usize],
    tip: usize,
    resolver: &Resolver,
) -> Result<Chain> {
    let root = &robot.links[tree.root];
    let joints_on_path: Vec<&urdf_rs::Joint> = path.iter().map(|&j| &robot.joints[j]).collect();
    let count = joints_on_path
        .iter()
        .filter(|j| j.joint_type != urdf_rs::JointType::Fixed)
        .count();
    if count > MAX_MOVING_JOINTS {
        return Err(UrdfError::TooManyJoints {
            root: root.name.clone(),
            tip: robot.links[tip].name.clone(),
            count,
        });
    }
    let mut joints = Vec::new();
    let mut meshes = Vec::new();
    // The current link's frame in the frame of the last moving joint.
    let mut pending = Frame::identity();
    resolver.add_meshes(root, None, &pending, &mut meshes)?;
    for joint in joints_on_path {
        pending *= pose(&joint.origin, &format!("joint `{}` origin", joint.name))?;
        if let Some(kind) = motion(joint)? {
            joints.push(chain_joint(joint, kind, pending)?);
            pending = Frame::identity();
        }
        let child = &robot.links[tree.link(joint, "child")?];
        let after = joints.len().checked_sub(1);
        resolver.add_meshes(child, after, &pending, &mut meshes)?;
    }
    Ok(Chain {
        root: root.name.clone(),
        tip: robot.links[tip].name.clone(),
        joints,
        flange: pending,
        meshes,
    })
}

/// Three numbers, all finite, else an error naming `what`.
fn finite3(v: &[f64; 3], what: impl FnOnce() -> String) -> Result<[f64; 3]> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(*v)
    } else {
        Err(UrdfError::NotFinite {
            what: what(),
            value: format!("{} {} {}", v[0], v[1], v[2]),
        })
    }
}

/// An `<origin xyz rpy>` as a frame: Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll).
fn pose(origin: &urdf_rs::Pose, what: &str) -> Result<Frame> {
    let [x, y, z] = finite3(&origin.xyz, || format!("{what} xyz"))?;
    let [roll, pitch, yaw] = finite3(&origin.rpy, || format!("{what} rpy"))?;
    // nalgebra's Euler angles are the same fixed-axis roll, then pitch, then yaw.
    Ok(Frame::from_parts(
        Translation3::new(x, y, z),
        Rotation3::from_euler_angles(roll, pitch, yaw),
    ))
}

/// How a joint on the chain moves: `None` for a fixed one.
fn motion(joint: &urdf_rs::Joint) -> Result<Option<Kind>> {
    use urdf_rs::JointType as T;
    let unsupported = |kind| {
        Err(UrdfError::UnsupportedJoint {
            joint: joint.name.clone(),
            kind,
        })
    };
    let kind = match joint.joint_type {
        T::Fixed => return Ok(None),
        T::Revolute | T::Continuous => Kind::Revolute,
        T::Prismatic => Kind::Prismatic,
        T::Floating => return unsupported("floating"),
        T::Planar => return unsupported("planar"),
        T::Spherical => return unsupported("spherical"),
    };
    if let Some(mimic) = &joint.mimic {
        return Err(UrdfError::Mimic {
            joint: joint.name.clone(),
            of: mimic.joint.clone(),
        });
    }
    Ok(Some(kind))
}

fn chain_joint(joint: &urdf_rs::Joint, kind: Kind, origin: Frame) -> Result<ChainJoint> {
    let name = joint.name.clone();
    let v = Vector3::from(finite3(&joint.axis.xyz, || format!("joint `{name}` axis"))?);
    // Scaled by its largest component first, so that no square over- or underflows.
    let largest = v.amax();
    if largest == 0.0 {
        return Err(UrdfError::ZeroAxis { joint: name });
    }
    let axis = Unit::new_normalize(v / largest);
    let limit = &joint.limit;
    let positive = |value: f64, what: &str| {
        if value.is_nan() {
            return Err(UrdfError::NotFinite {
                what: format!("joint `{name}` {what}"),
                value: "NaN".into(),
            });
        }
        Ok((value.is_finite() && value > 0.0).then_some(value))
    };
    Ok(ChainJoint {
        velocity: positive(limit.velocity, "velocity limit")?,
        effort: positive(limit.effort, "effort limit")?,
        limits: limits(joint)?,
        name,
        kind,
        origin,
        axis,
    })
}

/// The position limits of a revolute or prismatic joint; none for continuous.
fn limits(joint: &urdf_rs::Joint) -> Result<Option<(f64, f64)>> {
    use urdf_rs::JointType as T;
    let kind = match joint.joint_type {
        T::Revolute => "revolute",
        T::Prismatic => "prismatic",
        _ => return Ok(None),
    };
    let limit = &joint.limit;
    // urdf-rs gives a missing <limit> as all zeros (URDF before 1.2).
    if *limit == urdf_rs::JointLimit::default() {
        return Err(UrdfError::MissingLimits {
            joint: joint.name.clone(),
            kind,
        });
    }
    let (lower, upper) = (limit.lower, limit.upper);
    // URDF 1.2 gives a bound left out as an infinity: both left out is no limit.
    if lower == f64::NEG_INFINITY && upper == f64::INFINITY {
        return Ok(None);
    }
    if !lower.is_finite() || !upper.is_finite() {
        return Err(UrdfError::NotFinite {
            what: format!("joint `{}` limits", joint.name),
            value: format!("lower {lower} upper {upper}"),
        });
    }
    if lower > upper {
        return Err(UrdfError::LimitsReversed {
            joint: joint.name.clone(),
            lower,
            upper,
        });
    }
    Ok(Some((lower, upper)))
}

/// Where mesh file names point.
struct Resolver<'a> {
    base_dir: &'a Path,
    packages: &'a [PathBuf],
}

impl Resolver<'_> {
    /// The link's collision then visual geometries, at `link_frame` in the
    /// frame of moving joint `after`.
    fn add_meshes(
        &self,
        link: &urdf_rs::Link,
        after: Option<usize>,
        link_frame: &Frame,
        out: &mut Vec<LinkMesh>,
    ) -> Result<()> {
        let collisions = link
            .collision
            .iter()
            .map(|c| (Role::Collision, &c.origin, &c.geometry));
        let visuals = link
            .visual
            .iter()
            .map(|v| (Role::Visual, &v.origin, &v.geometry));
        for (role, origin, geometry) in collisions.chain(visuals) {
            let what = format!(
                "link `{}` {} origin",
                link.name,
                if role == Role::Visual {
                    "visual"
                } else {
                    "collision"
                }
            );
            out.push(LinkMesh {
                link: link.name.clone(),
                after,
                origin: link_frame * pose(origin, &what)?,
                geometry: self.geometry(&link.name, geometry)?,
                role,
            });
        }
        Ok(())
    }

    fn geometry(&self, link: &str, geometry: &urdf_rs::Geometry) -> Result<Geometry> {
        use urdf_rs::Geometry as G;
        let size = |values: &[f64], what: &str| {
            if values.iter().all(|v| v.is_finite() && *v >= 0.0) {
                Ok(())
            } else {
                Err(UrdfError::BadGeometry {
                    link: link.to_string(),
                    message: format!("{what} {values:?} is not a non-negative number"),
                })
            }
        };
        Ok(match geometry {
            G::Box { size: s } => size(&s.0, "box size").map(|_| Geometry::Box { size: s.0 })?,
            G::Cylinder { radius, length } => {
                size(&[*radius, *length], "cylinder radius and length").map(|_| {
                    Geometry::Cylinder {
                        radius: *radius,
                        length: *length,
                    }
                })?
            }
            G::Capsule { radius, length } => size(&[*radius, *length], "capsule radius and length")
                .map(|_| Geometry::Capsule {
                    radius: *radius,
                    length: *length,
                })?,
            G::Sphere { radius } => {
                size(&[*radius], "sphere radius").map(|_| Geometry::Sphere { radius: *radius })?
            }
            G::Mesh { filename, scale } => {
                let scale = scale.map_or([1.0; 3], |s| s.0);
                finite3(&scale, || format!("link `{link}` mesh scale"))?;
                Geometry::Mesh {
                    path: self.mesh(link, filename)?,
                    scale,
                }
            }
        })
    }

    /// The path of a mesh file name, which must exist.
    fn mesh(&self, link: &str, uri: &str) -> Result<PathBuf> {
        let path = if let Some(rest) = uri.strip_prefix("package://") {
            self.package(link, uri, rest)?
        } else if let Some(rest) = uri.strip_prefix("file://") {
            // An absolute path (file:///…) replaces the base; a relative one extends it.
            self.base_dir.join(rest)
        } else if uri.contains("://") || uri.is_empty() {
            return Err(UrdfError::UnsupportedUri {
                link: link.to_string(),
                uri: uri.to_string(),
            });
        } else {
            self.base_dir.join(uri)
        };
        if path.is_file() {
            Ok(path)
        } else {
            Err(UrdfError::MeshMissing {
                link: link.to_string(),
                uri: uri.to_string(),
                path,
            })
        }
    }

    /// `package://P/rest`: the nearest directory above the URDF named P, else
    /// the first package path entry holding a directory P (ROS's lookup,
    /// without package.xml manifests).
    fn package(&self, link: &str, uri: &str, rest: &str) -> Result<PathBuf> {
        let (package, inner) = rest.split_once('/').unwrap_or((rest, ""));
        if package.is_empty() || package == "." || package == ".." {
            return Err(UrdfError::UnsupportedUri {
                link: link.to_string(),
                uri: uri.to_string(),
            });
        }
        let inner = inner.trim_start_matches('/');
        // Absolute, so that the directories above a relative base are seen too.
        let base =
            std::fs::canonicalize(self.base_dir).unwrap_or_else(|_| self.base_dir.to_path_buf());
        if let Some(dir) = base
            .ancestors()
            .find(|a| a.file_name().is_some_and(|n| n == package))
        {
            return Ok(dir.join(inner));
        }
        if let Some(dir) = self
            .packages
            .iter()
            .map(|p| p.join(package))
            .find(|d| d.is_dir())
        {
            return Ok(dir.join(inner));
        }
        Err(UrdfError::PackageNotFound {
            link: link.to_string(),
            uri: uri.to_string(),
            package: package.to_string(),
            searched: self.packages.to_vec(),
        })
    }
}

#[cfg(test)]
#[path = "urdf_tests.rs"]
mod tests;
