id: syn-0533
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16184384172039745, volume: 0.1049044799463747, height: 0.6465116279069767}
- {id: 1, label: LEG_B, length: 0.23404853944404877, volume: 0.23583957099765387,
  height: 0.3420280745862142}
- {id: 2, label: BODY, length: 0.07354741414877645, volume: 0.17450564182772874, height: 0.5758582502768548}
- {id: 3, label: HEAD, length: 0.08852217870169649, volume: 0.12244441961791977, height: 0.7609011627906976}
- {id: 4, label: LEG_A, length: 0.2610087882003448, volume: 0.2587420399955312, height: 0.22834512976070093}
- {id: 5, label: ARM_A, length: 0.18102923778473595, volume: 0.10356384761479163,
  height: 0.8313953488372091}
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
