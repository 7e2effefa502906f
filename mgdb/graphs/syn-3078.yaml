id: syn-3078
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18342538619294238, volume: 0.10169862214769994,
  height: 0.5285320739866195}
- {id: 1, label: BODY, length: 0.07710109516457428, volume: 0.15411533134067218, height: 0.5059163059163059}
- {id: 2, label: UNLABELED, length: 0.011754357362488421, volume: 0.006488299190785157,
  height: 0.6103896103896104}
- {id: 3, label: HEAD, length: 0.0865556001601439, volume: 0.11183203324342057, height: 0.7207792207792206}
- {id: 4, label: LEG_B, length: 0.23306642339155742, volume: 0.26704089815557336,
  height: 0.20789527932385077}
- {id: 5, label: ARM_A, length: 0.16103021281936528, volume: 0.08755558795655027,
  height: 0.8116883116883117}
- {id: 6, label: LEG_A, length: 0.24706692490892831, volume: 0.27126922796529856,
  height: 0.20582447855175123}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
