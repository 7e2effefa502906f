id: syn-0169
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1812226651139966, volume: 0.10640677424508709, height: 0.617816091954023}
- {id: 1, label: HEAD, length: 0.07633709764437611, volume: 0.1054481546572935, height: 0.7789115646258504}
- {id: 2, label: BODY, length: 0.08576821105462014, volume: 0.1891675986579326, height: 0.5955026455026454}
- {id: 3, label: LEG_B, length: 0.25801701999731247, volume: 0.26569739575011986,
  height: 0.23378191856452712}
- {id: 4, label: ARM_A, length: 0.16485737082883853, volume: 0.09266656015337914,
  height: 0.8452380952380952}
- {id: 5, label: LEG_A, length: 0.23379763536085627, volume: 0.2406135165361879, height: 0.3881330309901739}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
