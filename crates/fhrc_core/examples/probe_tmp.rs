use std::collections::BTreeMap;
use fhrc_core::experiments::*;
use fhrc_core::experiments::conic_vs_ideal::board_operations;
use fhrc_core::stability::*;
use fhrc_core::task::{ForceModel, OperationType};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn main() {
    for mode in [GraspMode::Left, GraspMode::Right, GraspMode::Bimanual] {
        let settings = GraspSamplingSettings { mode, ..Default::default() };
        let sampler = GraspSampler::baxter(settings).unwrap();
        let object = settings.board.object();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let t = std::time::Instant::now();
        let samples: Vec<_> = (0..2000).filter_map(|_| sample_grasp_configuration(&sampler, &mut rng).unwrap()).collect();
        println!("{mode:?}: reachable {} of 2000 in {:?}", samples.len(), t.elapsed());
        let mut edges = BTreeMap::new();
        for s in &samples { for a in &s.arms { *edges.entry(format!("{:?}-{:?}", a.side, a.grasp.edge)).or_insert(0) += 1; } }
        println!("  edges {edges:?}");
        let opts = CheckOptions { force_model: ForceModel::Idealized, ..Default::default() };
        // gravity only: empty wrench
        let mut grav = 0; let mut reasons = BTreeMap::new();
        for s in &samples {
            let p = PreparedGrasp::new(&s.configuration, &object, &GripLimits::thesis(), &opts).unwrap();
            let v = p.check_wrenches(&[nalgebra::Vector6::zeros()]).unwrap();
            if v.is_stable() { grav += 1 } else if let Verdict::Unstable{reason,..} = v { *reasons.entry(format!("{reason:?}")).or_insert(0) += 1; }
        }
        println!("  gravity-only stable {grav}; reasons {reasons:?}");
        for kind in [OperationType::Cutting, OperationType::Drilling, OperationType::Puncturing] {
            let ops = board_operations(&settings.board, kind, [5,4]).unwrap();
            let mut ideal = 0; let mut conic = 0; let mut reasons = BTreeMap::new();
            for s in &samples {
                let p = PreparedGrasp::new(&s.configuration, &object, &GripLimits::thesis(), &opts).unwrap();
                for op in &ops {
                    let v = p.check_wrenches(&operation_wrenches(op, ForceModel::Idealized)).unwrap();
                    if v.is_stable() { ideal += 1; if p.check_wrenches(&operation_wrenches(op, ForceModel::Conic)).unwrap().is_stable() { conic += 1 } }
                    else if let Verdict::Unstable{reason,..} = v { *reasons.entry(format!("{reason:?}")).or_insert(0) += 1; }
                }
            }
            println!("  {kind}: ideal-stable {ideal} of {} (conic {conic}); top reasons {:?}", samples.len()*ops.len(), { let mut r: Vec<_> = reasons.into_iter().collect(); r.sort_by_key(|x| -x.1); r.truncate(5); r });
        }
    }
}
