id: syn-3968
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3810
nodes:
- {id: 0, label: LEG_B, length: 0.1828162630264673, volume: 0.12061786433848219, height: 0.16354679802955666}
- {id: 1, label: BODY_LEGS, length: 0.15854880321719755, volume: 0.4110141034251175,
  height: 0.5175056150085876}
- {id: 2, label: LEG_A, length: 0.18641558120259608, volume: 0.13498992612491606,
  height: 0.165268716992855}
- {id: 3, label: ARM_B, length: 0.1650883685042627, volume: 0.08448623237071859, height: 0.8303959131545339}
- {id: 4, label: HEAD, length: 0.07161817845006614, volume: 0.11672263263935527, height: 0.792513999410551}
- {id: 5, label: BODY, length: 0.02023861555064263, volume: 0.024983210208193416,
  height: 0.7011494252873561}
- {id: 6, label: ARM_A, length: 0.18874511913985217, volume: 0.10611148421759568,
  height: 0.8289032567049809}
- {id: 7, label: UNLABELED, length: 0.026529070908915375, volume: 0.0010745466756212222,
  height: 0.986206896551724}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [5, 6]
