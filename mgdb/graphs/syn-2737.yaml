id: syn-2737
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18661913173962372, volume: 0.14515959127778363,
  height: 0.7394986449864499}
- {id: 1, label: LEG_B, length: 0.21093376248471604, volume: 0.1984620246497419, height: 0.40098722415795585}
- {id: 2, label: LOWBODY, length: 0.022408427053798353, volume: 0.0220162224797219,
  height: 0.5731707317073171}
- {id: 3, label: BODY, length: 0.07115887320008467, volume: 0.1716001264089329, height: 0.6836441893830705}
- {id: 4, label: HEAD, length: 0.07607777067245053, volume: 0.11071315706309912, height: 0.9017216642754663}
- {id: 5, label: LOWBODY, length: 0.01199371477996587, volume: 0.012851574844622354,
  height: 0.573170731707317}
- {id: 6, label: ARM_A, length: 0.18698652300871452, volume: 0.1374697145264932, height: 0.7394986449864499}
- {id: 7, label: LEG_A, length: 0.23382179706064624, volume: 0.20172758874960497,
  height: 0.2584887613582018}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
