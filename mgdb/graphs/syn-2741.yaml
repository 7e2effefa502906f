id: syn-2741
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.17718412852217166, volume: 0.10708694290783842,
  height: 0.8045774647887325}
- {id: 1, label: LEG_B, length: 0.26441698587935614, volume: 0.23724037156872974,
  height: 0.2764849969381506}
- {id: 2, label: BODY, length: 0.08124164972469104, volume: 0.1878718296628744, height: 0.676056338028169}
- {id: 3, label: HEAD_UPARM, length: 0.2340712811595043, volume: 0.22325435758271575,
  height: 0.9495578119882082}
- {id: 4, label: LEG_A, length: 0.24308595471427688, volume: 0.24454649827784153,
  height: 0.2954749775247229}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
