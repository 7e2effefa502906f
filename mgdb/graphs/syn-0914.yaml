id: syn-0914
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.09983603033014202, volume: 0.07061543934542867,
  height: 0.8160469667318984}
- {id: 1, label: LOWBODY, length: 0.06898523854936668, volume: 0.11970828886517255,
  height: 0.6369863013698631}
- {id: 2, label: BODY, length: 0.030832261488345808, volume: 0.0228566346495909, height: 0.7397260273972603}
- {id: 3, label: HEAD_UPARM, length: 0.11922361902026786, volume: 0.2332799715403771,
  height: 0.8835616438356165}
- {id: 4, label: LEG_B, length: 0.2864504818565648, volume: 0.22500889363215942, height: 0.2686799501867994}
- {id: 5, label: LOWARM_A, length: 0.09358840201410464, volume: 0.07666310921380293,
  height: 0.7142857142857143}
- {id: 6, label: LEG_A, length: 0.30108396674120813, volume: 0.25186766275346856,
  height: 0.3202054794520548}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
