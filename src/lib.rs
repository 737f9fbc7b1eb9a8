//! stickslip: heave-driven axial stick-slip of a drill string hung in slips during a
//! connection on a floating rig, and the tool concepts that keep it rotating.
//!
//! Data flows one way:
//!
//! ```text
//! units ← domain ← mechanics, concepts, metocean, hydraulics, simulation, scoring ← input ← results ← present ← report, cli
//! ```
//!
//! * [`domain`]: the checked study in SI (well, string, steel, sea, every layer's settings);
//! * [`input`]: RON and CSV files → [`domain::Study`], every error of a file at once;
//! * the physics layers: [`mechanics`] (torque & drag, critical displacement, windows,
//!   minimum RPM, torsional vibration), [`concepts`] (PDM tool, swivel sub, rotating IRN,
//!   connection time and cost), [`metocean`] (wave spectra, heave RAOs, scatter diagrams,
//!   operability), [`hydraulics`] (surge and swab), [`simulation`] (the string in slips in
//!   the time domain), [`scoring`] (the trade study);
//! * [`results`]: the one orchestrator, a study → one typed [`results::StudyResult`];
//! * [`present`]: units, sentences and CSV layouts for people;
//! * [`report`] (HTML, PDF, JSON, CSV) and [`cli`] render a finished result;
//! * [`fuzzing`]: the fuzz targets' bodies, run by cargo-fuzz and by the stable test suite.
//!
//! The book (`docs/`, `mdbook build docs`) describes every layer, the study file and the
//! verification against the thesis.
//!
//! # References
//!
//! * Skrettingland, K. (2020). *Mitigating Axial Stick-Slip During Connections on a Floating
//!   Vessel*. Master's thesis in Petroleumsfag, Department of Geoscience and Petroleum,
//!   Norwegian University of Science and Technology (NTNU), Trondheim, June 2020. The base
//!   case, the equations numbered 4.x–6.x throughout the crate, the tool concepts and the
//!   trade study.
//! * Johancsik, C. A., Friesen, D. B. & Dawson, R. (1984). Torque and Drag in Directional
//!   Wells — Prediction and Measurement. *Journal of Petroleum Technology* 36(6), 987–992.
//!   SPE-11380-PA. Soft-string torque and drag ([`mechanics`]).
//! * Dareing, D. W. & Livesay, B. J. (1968). Longitudinal and Angular Drill-String
//!   Vibrations With Damping. *Journal of Engineering for Industry* 90(4), 671–679. The damped
//!   torsional wave model ([`mechanics::vibration`]).
//! * Karnopp, D. (1985). Computer Simulation of Stick-Slip Friction in Mechanical Dynamic
//!   Systems. *Journal of Dynamic Systems, Measurement, and Control* 107(1), 100–103. True
//!   sticking in the friction law ([`simulation`]).
//! * Hasselmann, K., Barnett, T. P., Bouws, E., Carlson, H., Cartwright, D. E., Enke, K.,
//!   Ewing, J. A., Gienapp, H., Hasselmann, D. E., Kruseman, P., Meerburg, A., Müller, P.,
//!   Olbers, D. J., Richter, K., Sell, W. & Walden, H. (1973). Measurements of Wind-Wave
//!   Growth and Swell Decay during the Joint North Sea Wave Project (JONSWAP).
//!   *Ergänzungsheft zur Deutschen Hydrographischen Zeitschrift*, Reihe A (8°), Nr. 12. The
//!   JONSWAP spectrum ([`metocean`], [`simulation`]).
//! * DNV GL (2019). *DNVGL-RP-C205 Environmental Conditions and Environmental Loads*.
//!   Recommended practice, section 3.5.5: the JONSWAP shape and peak enhancement factor.
//! * Burkhardt, J. A. (1961). Wellbore Pressure Surges Produced by Pipe Movement. *Journal of
//!   Petroleum Technology* 13(6), 595–605. SPE-1546-G. The effective annular velocity and the
//!   clinging constant ([`hydraulics`]).
//! * Bourgoyne, A. T. Jr., Millheim, K. K., Chenevert, M. E. & Young, F. S. Jr. (1986).
//!   *Applied Drilling Engineering*. SPE Textbook Series vol. 2, Society of Petroleum
//!   Engineers, Richardson, TX. Slot-flow surge and swab gradients ([`hydraulics`]).
//! * Hwang, C.-L. & Yoon, K. (1981). *Multiple Attribute Decision Making: Methods and
//!   Applications — A State-of-the-Art Survey*. Lecture Notes in Economics and Mathematical
//!   Systems 186, Springer, Berlin. TOPSIS ([`scoring`]).
//! * Saaty, T. L. (1980). *The Analytic Hierarchy Process: Planning, Priority Setting,
//!   Resource Allocation*. McGraw-Hill, New York. AHP weights ([`scoring`]).
//! * Lahdelma, R. & Salminen, P. (2001). SMAA-2: Stochastic Multicriteria Acceptability
//!   Analysis for Group Decision Making. *Operations Research* 49(3), 444–454. Monte-Carlo
//!   rank probabilities ([`scoring`]).
//! * Johannessen, K. & Nygaard, E. (2000). *Metocean Design Criteria for Kvitebjørn*. Statoil
//!   report C193-KVB-N-FD-0001; the same joint model of H_s and T_p in Johannessen, K.,
//!   Meling, T. S. & Haver, S. (2001), Joint Distribution for Wind and Waves in the Northern
//!   North Sea, *Proceedings of the Eleventh International Offshore and Polar Engineering
//!   Conference* (ISOPE), Stavanger. The embedded default site ([`metocean`]).

pub mod cli;
pub mod concepts;
pub mod domain;
pub mod fuzzing;
pub mod hydraulics;
pub mod input;
pub mod mechanics;
pub mod metocean;
pub mod present;
pub mod report;
pub mod results;
pub mod scoring;
pub mod simulation;
#[cfg(test)]
mod testing;
pub mod units;
