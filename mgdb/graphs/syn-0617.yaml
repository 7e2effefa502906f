id: syn-0617
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19409080776330023, volume: 0.1584507042253521, height: 0.7282706093189963}
- {id: 1, label: LEG_B, length: 0.22442353719621927, volume: 0.19498239436619716,
  height: 0.2711805555555556}
- {id: 2, label: BODY, length: 0.07746041616572157, volume: 0.17737676056338028, height: 0.674045138888889}
- {id: 3, label: HEAD, length: 0.06912377553317563, volume: 0.10981514084507042, height: 0.908234126984127}
- {id: 4, label: LOWBODY, length: 0.014065534090056299, volume: 0.016065140845070422,
  height: 0.5462962962962963}
- {id: 5, label: ARM_A, length: 0.1976422002137105, volume: 0.1563600352112676, height: 0.7298177083333333}
- {id: 6, label: LEG_A, length: 0.22319372903781654, volume: 0.18694982394366194,
  height: 0.253875968992248}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
