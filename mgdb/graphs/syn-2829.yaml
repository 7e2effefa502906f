id: syn-2829
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.18162510088458406, volume: 0.14153255888308644,
  height: 0.9127186009538951}
- {id: 1, label: HEAD, length: 0.030082093664708077, volume: 0.01236278375785996,
  height: 0.9313725490196079}
- {id: 2, label: BODY, length: 0.08209591080717137, volume: 0.19940317595651713, height: 0.6656862745098039}
- {id: 3, label: HEAD, length: 0.06232668899931659, volume: 0.05563252691036982, height: 0.8752100840336137}
- {id: 4, label: LEG_B, length: 0.22416563342998314, volume: 0.2539699456463818, height: 0.3979084967320261}
- {id: 5, label: LEG_A, length: 0.24173334012913525, volume: 0.24597676649259304,
  height: 0.26104328523862375}
- {id: 6, label: ARM_A, length: 0.1779712320851015, volume: 0.09112224235319195, height: 0.8038699690402478}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
