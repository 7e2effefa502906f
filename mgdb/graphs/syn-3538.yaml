id: syn-3538
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18392379624659333, volume: 0.1181942870773451, height: 0.6968907417057496}
- {id: 1, label: LEG_B, length: 0.23351440046935104, volume: 0.2458703560140736, height: 0.2198767046515972}
- {id: 2, label: LOWBODY, length: 0.06584449051060802, volume: 0.17067207346890095,
  height: 0.5449427295670743}
- {id: 3, label: BODY, length: 0.01890231861068889, volume: 0.028803148667183493,
  height: 0.6476897689768977}
- {id: 4, label: LEG_A, length: 0.2331523618345483, volume: 0.23626930645834573, height: 0.2198767046515972}
- {id: 5, label: HEAD, length: 0.07649606159680626, volume: 0.11867135786272288, height: 0.7425742574257426}
- {id: 6, label: ARM_A, length: 0.1592161133617546, volume: 0.08044606118432822, height: 0.8217821782178217}
- {id: 7, label: UNLABELED, length: 0.028950457369649716, volume: 0.001073409267100006,
  height: 0.9900990099009903}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
