//! The whole case study for one motor as one value: the course project and
//! the exam, each problem derived once, and the list of every derived
//! quantity that the text table, the JSON and the HTML report read.

use std::path::{Path, PathBuf};

use crate::exam::{Exam, ExamParams, Nsd};
use crate::project::Project;
use crate::report::{self, Document, ReportError};
use crate::{DcMotor, MotorError, Quantity};

/// The case study of one motor, derived once: the course project
/// ([`Project`]: A-1 … C-1) and the exam ([`Exam`]: problems 1–6, with
/// [`ExamParams::default`]), and every derived quantity in reading order.
///
/// The plant's matrix exponential `e^{AT}` is computed once, by B-1, and
/// the exam's plant `NSD(z)` is read from it; B-2 builds on B-1, B-3 on A-1,
/// A-2 and B-2, C-1 on B-2. The views — [`Study::text_table`],
/// [`Study::json`], [`Study::document`], [`Study::render_html`],
/// [`Study::write_report`] — derive nothing: they read this value, so they
/// show the same numbers. The parts are read through accessors, so the
/// quantity list cannot fall out of step with the problems it lists.
///
/// # Examples
/// Golden `000.B1.wn` (551.2494617 rad/s) and `001.NSD` (`A1 = Φ11`):
/// ```
/// use zplane_motor::{DcMotor, Study};
///
/// let s = Study::derive(&DcMotor::default())?;
/// assert!((s.project().b1().omega_n - 551.2494617).abs() < 1e-6);
/// assert_eq!(s.exam().nsd.a1, s.project().b1().expm.phi[0][0]);
/// let wn = s.quantities().iter().find(|q| q.name == "B1.wn").unwrap();
/// assert_eq!(s.json()["quantities"]["B1.wn"]["id"], wn.id);
/// assert!(s.text_table().lines().any(|l| l.starts_with("B1.wn ")));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Study {
    motor: DcMotor,
    project: Project,
    exam: Exam,
    quantities: Vec<Quantity>,
}

impl Study {
    /// Derives the project and the exam for the motor, each problem once.
    ///
    /// # Errors
    /// The errors of [`Project::derive`], then those of [`Exam::derive`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, ParamName, Study};
    ///
    /// let m = DcMotor::default().with(ParamName::Rp, "26/5".parse().unwrap());
    /// let s = Study::derive(&m)?;
    /// assert_eq!(s.motor(), &m);
    /// assert!(s.quantities().iter().all(|q| q.seed.is_none())); // not the seeds' motor
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn derive(motor: &DcMotor) -> Result<Self, MotorError> {
        let project = Project::derive(motor)?;
        let plant = Nsd::from_zoh(&project.b1().expm, motor)?;
        let exam = Exam::derive_on(motor, &ExamParams::default(), plant)?;
        let mut quantities = project.quantities();
        quantities.extend(exam.quantities());
        Ok(Self { motor: motor.clone(), project, exam, quantities })
    }

    /// The motor.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let s = Study::derive(&DcMotor::default())?;
    /// assert_eq!(s.motor().get("T").map(|q| q.to_string()), Some("1/5000".into()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn motor(&self) -> &DcMotor {
        &self.motor
    }

    /// The course project, A-1 … C-1.
    ///
    /// # Examples
    /// Golden `000.B2.A1_B1`:
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let s = Study::derive(&DcMotor::default())?;
    /// assert!((s.project().b2.a1 - 0.880492433).abs() < 1e-9);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn project(&self) -> &Project {
        &self.project
    }

    /// The exam, problems 1–6.
    ///
    /// # Examples
    /// Golden `001.P4.CFF` (the gain `1/B1`):
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let s = Study::derive(&DcMotor::default())?;
    /// assert_eq!(format!("{:.4}", s.exam().feedforward.controller.zpk()?), "22.8725 (z - 0.8805)/z");
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn exam(&self) -> &Exam {
        &self.exam
    }

    /// Every derived quantity: the project's (A-1 … C-1), then the exam's
    /// (problems 1–6), in reading order.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let s = Study::derive(&DcMotor::default())?;
    /// assert_eq!(s.quantities().first().map(|q| q.id), Some("000.A1.T_over_Jm"));
    /// assert!(s.quantities().iter().any(|q| q.id.starts_with("001.P6")));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> &[Quantity] {
        &self.quantities
    }

    /// The names of the quantities whose values are not finite (NaN or
    /// infinite): parameters far from the seeds' can make a derivation
    /// overflow (`T = 1000` s underflows `e^{-T R_p/L_p}` and divides by
    /// zero), and such a value is no answer. Empty for the seeds' motor.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, ParamName, Study};
    /// assert!(Study::derive(&DcMotor::default())?.not_finite().is_empty());
    /// let far = DcMotor::default().with(ParamName::T, "1000".parse().unwrap());
    /// assert!(Study::derive(&far)?.not_finite().contains(&"B2.W_over_Ia.b0"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn not_finite(&self) -> Vec<&str> {
        self.quantities.iter().filter(|q| !q.value.is_finite()).map(|q| q.name.as_str()).collect()
    }

    /// The aligned text table of every quantity (`zplane motor`), as
    /// [`report::text_table`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let t = Study::derive(&DcMotor::default())?.text_table();
    /// assert!(t.starts_with("name"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn text_table(&self) -> String {
        report::text_table(&self.quantities)
    }

    /// Every quantity by name as JSON, with the motor (`zplane motor
    /// --json`), as [`report::quantities_json`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let j = Study::derive(&DcMotor::default())?.json();
    /// assert_eq!(j["motor"]["Rp"]["exact"], "13/5");
    /// assert_eq!(j["seed_motor"], true);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn json(&self) -> serde_json::Value {
        report::quantities_json(&self.motor, &self.quantities)
    }

    /// The report as a [`Document`]: its tables, equations and figures read
    /// from this study.
    ///
    /// # Errors
    /// [`ReportError::Plot`] when a figure cannot be drawn (a response that
    /// is not finite); the errors of the zero-pole forms the sections print.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let doc = Study::derive(&DcMotor::default())?.document()?;
    /// assert_eq!(doc.sections.first().map(|s| s.id.as_str()), Some("A-1"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn document(&self) -> Result<Document, MotorError> {
        report::document_of(self)
    }

    /// The report page as HTML (`zplane motor --out`).
    ///
    /// # Errors
    /// As [`Study::document`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// let html = Study::derive(&DcMotor::default())?.render_html()?;
    /// assert!(html.starts_with("<!DOCTYPE html>"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn render_html(&self) -> Result<String, MotorError> {
        let doc = self.document()?;
        Ok(report::render_document(&doc, self.motor == DcMotor::default()).html)
    }

    /// Writes the report page to `dir/index.html` (creating `dir` if
    /// needed) and returns the file's path.
    ///
    /// # Errors
    /// As [`Study::render_html`], and [`ReportError::Io`] when the directory
    /// or the file cannot be written.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, Study};
    /// // A directory of its own under the system's temporary directory.
    /// let dir = std::env::temp_dir().join(format!("zplane-study-report-{}", std::process::id()));
    /// let path = Study::derive(&DcMotor::default())?.write_report(&dir)?;
    /// assert_eq!(path, dir.join("index.html"));
    /// assert!(std::fs::read_to_string(&path).is_ok_and(|h| h.ends_with("</html>\n")));
    /// std::fs::remove_dir_all(&dir).ok();
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn write_report(&self, dir: &Path) -> Result<PathBuf, MotorError> {
        let html = self.render_html()?;
        let io = |p: &Path, e: std::io::Error| ReportError::Io {
            path: p.display().to_string(),
            message: e.to_string(),
        };
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        let path = dir.join(report::REPORT_FILE);
        std::fs::write(&path, html).map_err(|e| io(&path, e))?;
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::runs::counts;

    fn runs(f: impl FnOnce()) -> BTreeMap<&'static str, usize> {
        counts::take();
        f();
        counts::take()
    }

    /// Each problem of the study runs once, and the plant's matrix
    /// exponential once; the other two exponentials are different matrices:
    /// the fine grid `h = T/20` of C-1's Fig. 5 and problem 6's model motor.
    #[test]
    fn a_study_derives_each_problem_once() {
        let r = runs(|| {
            Study::derive(&DcMotor::default()).unwrap();
        });
        let once =
            ["A-1", "A-2", "B-1", "B-2", "B-3", "C-1", "expm(T/N)", "P1", "P2", "P3", "P4 CFF"];
        for what in once {
            assert_eq!(r.get(what), Some(&1), "{what}: {r:?}");
        }
        // The plant (B-1, shared by the exam) and problem 6's model motor.
        assert_eq!(r.get("expm(T)"), Some(&2), "{r:?}");
        // The exam's plant NSD(z) from B-1's exponential, and the model's.
        assert_eq!(r.get("NSD"), Some(&2), "{r:?}");
        // Problems 1–5 share one design, problem 6 has its own.
        for what in ["exam loops (exact)", "exam loops (symbolic)", "exam current loops"] {
            assert_eq!(r.get(what), Some(&2), "{what}: {r:?}");
        }
        assert_eq!(r.len(), once.len() + 5, "nothing else runs: {r:?}");
    }

    /// The views read the study: the table, the JSON and the report derive
    /// nothing.
    #[test]
    fn the_views_derive_nothing() {
        let s = Study::derive(&DcMotor::default()).unwrap();
        let r = runs(|| {
            let _ = s.text_table();
            let _ = s.json();
            let _ = s.document().unwrap();
        });
        assert!(r.is_empty(), "{r:?}");
    }

    /// The one value and the problem functions, each deriving on its own,
    /// give the same results: the sharing changes no number.
    #[test]
    fn the_study_agrees_with_the_problem_functions() {
        use crate::{exam, project};
        let (m, p) = (DcMotor::default(), ExamParams::default());
        let s = Study::derive(&m).unwrap();
        let mut alone = project::a1(&m).unwrap().quantities();
        alone.extend(project::a2(&m).unwrap().quantities());
        alone.extend(project::b1(&m).unwrap().quantities());
        alone.extend(project::b2(&m).unwrap().quantities());
        alone.extend(project::b3(&m).unwrap().quantities());
        alone.extend(project::c1(&m).unwrap().quantities());
        let n = alone.len();
        assert_eq!(&s.quantities()[..n], alone.as_slice());
        let e = s.exam();
        assert_eq!(e.nsd, exam::nsd(&m).unwrap());
        assert_eq!(e.pi, exam::pi_control(&m, &p).unwrap());
        assert_eq!(e.deadbeat, exam::deadbeat_control(&m).unwrap());
        assert_eq!(e.one_step_delay, exam::one_step_delay(&m, &p).unwrap());
        assert_eq!(e.feedforward, exam::feedforward(&m).unwrap());
        assert_eq!(e.nominal, exam::current_loops(&m, &m, &p).unwrap());
        assert_eq!(e.sensitivity, exam::parameter_sensitivity(&m, &p).unwrap());
        assert_eq!(&s.quantities()[n..], e.quantities().as_slice());
    }
}
