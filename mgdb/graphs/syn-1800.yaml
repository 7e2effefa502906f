id: syn-1800
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16984838186867768, volume: 0.0996023664048104, height: 0.8591331269349846}
- {id: 1, label: LEG_B, length: 0.24658696685795686, volume: 0.2573950150324896, height: 0.2678018575851393}
- {id: 2, label: BODY, length: 0.07437317847316675, volume: 0.17631655513529243, height: 0.6916118421052632}
- {id: 3, label: HEAD, length: 0.13163169201900707, volume: 0.12860052371254002, height: 0.9351179673321234}
- {id: 4, label: LEG_A, length: 0.21024977210838386, volume: 0.23683444864707598,
  height: 0.4590311004784689}
- {id: 5, label: ARM_A, length: 0.16731000867280765, volume: 0.10125109106779169,
  height: 0.8606811145510836}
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
