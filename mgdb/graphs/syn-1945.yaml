id: syn-1945
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.10327787218425293, volume: 0.025826830174656264,
  height: 0.662109820004557}
- {id: 1, label: ARM_B, length: 0.06863656173737685, volume: 0.07989594946116686,
  height: 0.8071625344352616}
- {id: 2, label: UNLABELED, length: 0.025214568157570984, volume: 0.00046451133407655155,
  height: 0.7673160173160173}
- {id: 3, label: LEG_B, length: 0.23928360444968158, volume: 0.2307692307692308, height: 0.4005359719645433}
- {id: 4, label: BODY, length: 0.07335119680880178, volume: 0.1959308807134894, height: 0.6820887445887445}
- {id: 5, label: HEAD, length: 0.0794300447564346, volume: 0.12188777406168712, height: 0.9017857142857142}
- {id: 6, label: LEG_A, length: 0.25598195948241903, volume: 0.24563359345968044,
  height: 0.25748917748917755}
- {id: 7, label: ARM_A, length: 0.15482419242346224, volume: 0.09959123002601265,
  height: 0.7096474953617812}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
