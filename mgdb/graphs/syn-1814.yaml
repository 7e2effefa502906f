id: syn-1814
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.22219042017890106, volume: 0.2158334114998593, height: 0.44535951853025024}
- {id: 1, label: ARM_B, length: 0.16240396121640574, volume: 0.09886502204296033,
  height: 0.683673469387755}
- {id: 2, label: BODY, length: 0.08091150741375708, volume: 0.15992871212831816, height: 0.6891774891774891}
- {id: 3, label: LEG_A, length: 0.28401947388564464, volume: 0.28637088453240783,
  height: 0.2761578044596912}
- {id: 4, label: HEAD, length: 0.08862793848152248, volume: 0.13507175687083764, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.1618466988237691, volume: 0.10393021292561674, height: 0.7091836734693878}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
