id: syn-3771
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_B, length: 0.26573740204413643, volume: 0.15109136060645667,
  height: 0.2259615384615385}
- {id: 1, label: BODY_LEGS, length: 0.1925372037145748, volume: 0.4455626715462031,
  height: 0.6312500000000001}
- {id: 2, label: LEG_A, length: 0.2707935134345865, volume: 0.14076591295255522, height: 0.22532051282051277}
- {id: 3, label: HEAD_UPARM, length: 0.10559245035944213, volume: 0.17461769703306756,
  height: 0.8999999999999999}
- {id: 4, label: ARM_A, length: 0.16533943044726002, volume: 0.08796235786171741,
  height: 0.7175}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
