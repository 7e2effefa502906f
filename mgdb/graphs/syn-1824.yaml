id: syn-1824
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17449788251551743, volume: 0.09386869234943027,
  height: 0.7647058823529411}
- {id: 1, label: LEG_B, length: 0.21996221075353764, volume: 0.26044492674986436,
  height: 0.25229908036785287}
- {id: 2, label: LOWBODY, length: 0.062294671280574254, volume: 0.0716223548562127,
  height: 0.5690866510538641}
- {id: 3, label: LOWBODY, length: 0.015824400250520662, volume: 0.010037981551817688,
  height: 0.5}
- {id: 4, label: BODY, length: 0.053024952230239446, volume: 0.10535359016096944,
  height: 0.6161202185792349}
- {id: 5, label: HEAD, length: 0.08356621296895211, volume: 0.11846626876469524, height: 0.8678881388621025}
- {id: 6, label: LEG_A, length: 0.21633178748514115, volume: 0.24923132573702297,
  height: 0.24668227946916474}
- {id: 7, label: ARM_A, length: 0.1744978825155174, volume: 0.09097485982998733, height: 0.7651880424300869}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
