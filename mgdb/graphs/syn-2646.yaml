id: syn-2646
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1772347450440396, volume: 0.10075219832609385, height: 0.8536585365853656}
- {id: 1, label: BODY, length: 0.08477581065772606, volume: 0.19652505562029873, height: 0.6897018970189702}
- {id: 2, label: HEAD, length: 0.07172366847210751, volume: 0.10912172899671573, height: 0.9077743902439025}
- {id: 3, label: LEG_B, length: 0.23720414650472132, volume: 0.24992054243034217,
  height: 0.4124661246612466}
- {id: 4, label: LEG_A, length: 0.2557936725166077, volume: 0.2447293145460324, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.17326795680479778, volume: 0.09895116008051699,
  height: 0.8536585365853657}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
