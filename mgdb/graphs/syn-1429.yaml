id: syn-1429
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1728479963419421, volume: 0.09781041038416154, height: 0.7010073260073261}
- {id: 1, label: LEG_B, length: 0.24114182274193355, volume: 0.24570604431624493,
  height: 0.3983739837398374}
- {id: 2, label: BODY, length: 0.0925724282922128, volume: 0.20794545692933, height: 0.6737891737891739}
- {id: 3, label: LEG_A, length: 0.2654836725875997, volume: 0.2429526681526157, height: 0.25384615384615383}
- {id: 4, label: HEAD, length: 0.08442810467921245, volume: 0.10987282024387046, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.14352597535709943, volume: 0.09571259997377737,
  height: 0.7131410256410257}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
