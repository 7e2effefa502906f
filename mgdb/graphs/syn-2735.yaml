id: syn-2735
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18941294370965542, volume: 0.14431023521932612,
  height: 0.7394986449864499}
- {id: 1, label: LEG_B, length: 0.2376951555449339, volume: 0.21010807374443738, height: 0.2584887613582018}
- {id: 2, label: LOWBODY, length: 0.014591358362956018, volume: 0.011019283746556474,
  height: 0.5745257452574526}
- {id: 3, label: BODY, length: 0.06762829072673919, volume: 0.16942148760330578, height: 0.6892784552845529}
- {id: 4, label: HEAD, length: 0.07721670527351047, volume: 0.11135833863106588, height: 0.9017216642754663}
- {id: 5, label: LOWBODY, length: 0.01663655673452498, volume: 0.01854206399660945,
  height: 0.5772357723577236}
- {id: 6, label: ARM_A, length: 0.19064269356917204, volume: 0.1425090061453698, height: 0.7408536585365854}
- {id: 7, label: LEG_A, length: 0.20617629607850796, volume: 0.1927315109133291, height: 0.4509423503325941}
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
