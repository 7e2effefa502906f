id: syn-1873
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.31120052020356054, volume: 0.20378932100444203,
  height: 0.7630878438331855}
- {id: 1, label: BODY, length: 0.04777870269175784, volume: 0.03036896020306409, height: 0.8376811594202899}
- {id: 2, label: LOWBODY, length: 0.08290665190586333, volume: 0.17967546006708365,
  height: 0.638533674339301}
- {id: 3, label: UNLABELED, length: 0.014734504159387327, volume: 0.006255099265705738,
  height: 0.7922705314009661}
- {id: 4, label: HEAD, length: 0.06325365298841265, volume: 0.11621793128456168, height: 0.9057971014492754}
- {id: 5, label: LEG_B, length: 0.24806145993696058, volume: 0.2441301785876167, height: 0.2615436467812605}
- {id: 6, label: LEG_A, length: 0.23206450811405782, volume: 0.21956304958752607,
  height: 0.2732919254658385}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
