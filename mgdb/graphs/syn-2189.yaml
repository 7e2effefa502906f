id: syn-2189
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1866115123317054, volume: 0.11440385940730531, height: 0.8427601809954751}
- {id: 1, label: LEG_B, length: 0.24374247831021786, volume: 0.25285243893100545,
  height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.07302453085898382, volume: 0.15483574546289913, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09224468374879015, volume: 0.12941266559460907, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2159504350718413, volume: 0.23493376215636724, height: 0.4682692307692307}
- {id: 5, label: ARM_A, length: 0.18842635967846133, volume: 0.11356152844781375,
  height: 0.8423831070889894}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
