id: syn-1964
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19958681022046332, volume: 0.1591695501730104, height: 0.6972624798711755}
- {id: 1, label: LEG_B, length: 0.2274608113031966, volume: 0.18816047881791828, height: 0.23696271522358484}
- {id: 2, label: LOWBODY, length: 0.021166674477374463, volume: 0.03824932198634621,
  height: 0.5024154589371981}
- {id: 3, label: BODY, length: 0.08338268435198613, volume: 0.16665108014588986, height: 0.6313405797101449}
- {id: 4, label: HEAD, length: 0.08274805329729898, volume: 0.12138782380996914, height: 0.8832054560954818}
- {id: 5, label: LEG_A, length: 0.2303572896560556, volume: 0.22126624894790986, height: 0.26935312831389185}
- {id: 6, label: ARM_A, length: 0.15529767669362488, volume: 0.10511549611895633,
  height: 0.6627647714604237}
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
