id: syn-3046
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2390652753508885, volume: 0.23172205438066465, height: 0.2475097617340027}
- {id: 1, label: BODY, length: 0.07614522389769834, volume: 0.19954682779456193, height: 0.6119434040782356}
- {id: 2, label: ARM_B, length: 0.18627887549415684, volume: 0.10566465256797584,
  height: 0.828867761452031}
- {id: 3, label: UNLABELED, length: 0.011056750239471468, volume: 0.004909365558912387,
  height: 0.7191011235955056}
- {id: 4, label: HEAD, length: 0.07636593757370214, volume: 0.1154833836858006, height: 0.8202247191011236}
- {id: 5, label: LEG_A, length: 0.24873965557732916, volume: 0.24395770392749247,
  height: 0.2432209737827715}
- {id: 6, label: ARM_A, length: 0.1623482818667535, volume: 0.09871601208459214, height: 0.6752446538600944}
edges:
- [0, 1]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 6]
