id: syn-1786
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1709101747492508, volume: 0.10959162501178912, height: 0.8431372549019609}
- {id: 1, label: LEG_B, length: 0.2222264731157817, volume: 0.23389606715080638, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.08366021710663485, volume: 0.19447326228425918, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07848005397563125, volume: 0.11609921720267849, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.27381290630345057, volume: 0.23785721022352166,
  height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.17091017474925074, volume: 0.1080826181269452, height: 0.8431372549019609}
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
