id: syn-2970
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.0833012313533528, volume: 0.13436299035602928,
  height: 0.9155844155844155}
- {id: 1, label: BODY_UPARM, length: 0.10867462322905493, volume: 0.2634326734827061,
  height: 0.7142857142857142}
- {id: 2, label: ARM_A, length: 0.1909161988987024, volume: 0.07816692045536944, height: 0.8528138528138527}
- {id: 3, label: LEG_B, length: 0.31534824979036313, volume: 0.2823580596040896, height: 0.2815584415584415}
- {id: 4, label: LEG_A, length: 0.30175969672852676, volume: 0.24167935610180552,
  height: 0.47430830039525684}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
