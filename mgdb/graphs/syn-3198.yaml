id: syn-3198
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.025790765820068094, volume: 0.001207000603500302,
  height: 0.9735772357723579}
- {id: 1, label: ARM_B, length: 0.16056253018235458, volume: 0.09369342184671094,
  height: 0.9005912786400593}
- {id: 2, label: UNLABELED, length: 0.01867937444214075, volume: 0.0008298129149064575,
  height: 0.9853658536585366}
- {id: 3, label: LEG_B, length: 0.2234904995812715, volume: 0.24917018708509356, height: 0.27059364933271973}
- {id: 4, label: UNLABELED, length: 0.01144642788453685, volume: 0.004601689800844902,
  height: 0.7926829268292683}
- {id: 5, label: BODY, length: 0.06938247290187385, volume: 0.1824834037417019, height: 0.676829268292683}
- {id: 6, label: HEAD, length: 0.10921743526722075, volume: 0.12039831019915512, height: 0.9234146341463414}
- {id: 7, label: LEG_A, length: 0.2234904995812715, volume: 0.23906155703077853, height: 0.2703635526921307}
- {id: 8, label: ARM_A, length: 0.15793999433926204, volume: 0.1085546167773084, height: 0.8332137733142037}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
