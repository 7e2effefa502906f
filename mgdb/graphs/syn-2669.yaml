id: syn-2669
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1696292715067146, volume: 0.10113078728397695, height: 0.8492975734355045}
- {id: 1, label: BODY, length: 0.08114530217823036, volume: 0.1962876040110945, height: 0.6494252873563218}
- {id: 2, label: LEG_B, length: 0.240006384451183, volume: 0.2518668657990185, height: 0.3887611749680715}
- {id: 3, label: UNLABELED, length: 0.01497914699137177, volume: 0.009921058246212928,
  height: 0.7598978288633461}
- {id: 4, label: HEAD, length: 0.0711272998445751, volume: 0.10774482611478559, height: 0.861558109833972}
- {id: 5, label: LEG_A, length: 0.25881551992590907, volume: 0.24621292937913378,
  height: 0.2550422901756669}
- {id: 6, label: ARM_A, length: 0.1642970751020161, volume: 0.08683592916577768, height: 0.7054916985951469}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
