id: syn-2937
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.01667370030018034, volume: 0.0006903958269407795,
  height: 0.8961148648648648}
- {id: 1, label: UNLABELED, length: 0.014677371319431814, volume: 0.0004602638846271863,
  height: 0.90625}
- {id: 2, label: ARM_B, length: 0.16380847020827574, volume: 0.09320343663700523,
  height: 0.8633292383292384}
- {id: 3, label: UNLABELED, length: 0.018005762443840917, volume: 0.0004602638846271863,
  height: 0.9163851351351351}
- {id: 4, label: BODY, length: 0.06845159742293759, volume: 0.18341515802393374, height: 0.6421734234234233}
- {id: 5, label: LEG_B, length: 0.23405613013391377, volume: 0.2565204050322185, height: 0.25955955955955956}
- {id: 6, label: HEAD, length: 0.07695329888810033, volume: 0.12672598956735195, height: 0.8843843843843843}
- {id: 7, label: ARM_A, length: 0.17073954470940428, volume: 0.09941699907947224,
  height: 0.866023166023166}
- {id: 8, label: LEG_A, length: 0.21051366819770628, volume: 0.2384166922368825, height: 0.2703681942812379}
- {id: 9, label: UNLABELED, length: 0.012479361495515333, volume: 0.0004602638846271863,
  height: 0.9189189189189189}
- {id: 10, label: UNLABELED, length: 0.013641094880693523, volume: 0.00023013194231359316,
  height: 0.9087837837837837}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 8]
- [6, 7]
- [7, 9]
- [7, 10]
- [9, 10]
