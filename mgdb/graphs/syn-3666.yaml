id: syn-3666
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18323546641264604, volume: 0.15019552079630288,
  height: 0.4903055229142185}
- {id: 1, label: LEG_B, length: 0.05275309401794849, volume: 0.09793814432989692,
  height: 0.3858695652173913}
- {id: 2, label: LEG_A, length: 0.1897789875572443, volume: 0.12714776632302408, height: 0.17097532314923622}
- {id: 3, label: HEAD, length: 0.08347395535755434, volume: 0.12465931982462379, height: 0.706308610400682}
- {id: 4, label: BODY, length: 0.05940831176443698, volume: 0.15357269818698902, height: 0.5108695652173914}
- {id: 5, label: UNLABELED, length: 0.011938174272070837, volume: 0.004976892996800569,
  height: 0.6002415458937198}
- {id: 6, label: ARM_A, length: 0.1910380433236345, volume: 0.10173006280364973, height: 0.814825695260478}
- {id: 7, label: LEG_A, length: 0.22837396729446457, volume: 0.23977959473871313,
  height: 0.2257699275362319}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
