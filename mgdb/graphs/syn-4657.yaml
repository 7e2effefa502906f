id: syn-4657
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1005
nodes:
- {id: 0, label: ARM_B, length: 0.13811547013068887, volume: 0.11266356176535816,
  height: 0.6532887402452622}
- {id: 1, label: UNLABELED, length: 0.02137065304942509, volume: 0.0011088933244621866,
  height: 0.5021367521367522}
- {id: 2, label: UNLABELED, length: 0.021791287979067483, volume: 0.001478524432616249,
  height: 0.4829059829059829}
- {id: 3, label: HEAD_UPARM, length: 0.09246429626775868, volume: 0.18843793893694094,
  height: 0.8969331322272499}
- {id: 4, label: BODY, length: 0.030330560549094717, volume: 0.02934870998743254,
  height: 0.7564102564102565}
- {id: 5, label: BODY_LEGS, length: 0.11138841201877794, volume: 0.2619206032379685,
  height: 0.6089743589743589}
- {id: 6, label: LEG_B, length: 0.22411044898358798, volume: 0.17380054705404005,
  height: 0.23760683760683765}
- {id: 7, label: ARM_A, length: 0.1336516824809387, volume: 0.06756856657056258, height: 0.5895577852099593}
- {id: 8, label: LEG_A, length: 0.2267771885406604, volume: 0.16367265469061876, height: 0.2710301394511921}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
