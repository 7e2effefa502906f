id: syn-4315
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.14126810456580047, volume: 0.10038659793814435,
  height: 0.7479166666666668}
- {id: 1, label: LEG_A, length: 0.17492704558724292, volume: 0.08363402061855671,
  height: 0.1618716931216931}
- {id: 2, label: BODY_LEGS, length: 0.22459660318010252, volume: 0.4978092783505155,
  height: 0.5765335648148149}
- {id: 3, label: ARM_B, length: 0.17816506574633095, volume: 0.11018041237113403,
  height: 0.6512345679012346}
- {id: 4, label: HEAD, length: 0.10000251920886706, volume: 0.12371134020618557, height: 0.9087301587301588}
- {id: 5, label: LEG_B, length: 0.18104066171165625, volume: 0.08427835051546392,
  height: 0.15820561941251596}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
