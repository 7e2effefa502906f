id: syn-2995
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25438704730483097, volume: 0.2577536886479976, height: 0.2698689231790277}
- {id: 1, label: BODY_ARM, length: 0.0820500513794574, volume: 0.15906353507979526,
  height: 0.6645071138211383}
- {id: 2, label: LEG_A, length: 0.2575589261560527, volume: 0.2401385124962361, height: 0.2588075880758807}
- {id: 3, label: ARM_B, length: 0.20010182911609986, volume: 0.11464920204757605,
  height: 0.6919037940379406}
- {id: 4, label: HEAD_UPARM, length: 0.10092414193027086, volume: 0.16071966275218308,
  height: 0.8838414634146342}
- {id: 5, label: ARM_A, length: 0.10497800411328825, volume: 0.067675398976212, height: 0.7281771501925547}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
