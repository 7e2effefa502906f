id: syn-1103
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08106100208075429, volume: 0.022119251617415632,
  height: 0.7902621722846441}
- {id: 1, label: ARM_B, length: 0.08809308937812527, volume: 0.09494666899807658,
  height: 0.7043539325842697}
- {id: 2, label: LOWARM_A, length: 0.081252924451613, volume: 0.044238503234831264,
  height: 0.8230337078651685}
- {id: 3, label: LEG_B, length: 0.2034467319033324, volume: 0.23054729847875502, height: 0.34124011652101544}
- {id: 4, label: HEAD, length: 0.0729961149843856, volume: 0.08043364224514775, height: 0.7471910112359552}
- {id: 5, label: LOWBODY, length: 0.06804682779386126, volume: 0.17642944570729147,
  height: 0.5612983770287141}
- {id: 6, label: BODY, length: 0.018827498683310292, volume: 0.025091799265605876,
  height: 0.6573033707865168}
- {id: 7, label: LEG_A, length: 0.2227682428601215, volume: 0.250218569680014, height: 0.22605076987099446}
- {id: 8, label: ARM_A, length: 0.1635075678644965, volume: 0.0759748207728624, height: 0.8370786516853931}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 8]
