id: syn-2728
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.3113900098951609, volume: 0.2023409669211196, height: 0.8085985944605211}
- {id: 1, label: LOWBODY, length: 0.050314361263757545, volume: 0.03582697201017812,
  height: 0.7006651884700664}
- {id: 2, label: BODY, length: 0.034435198736696745, volume: 0.059134860050890595,
  height: 0.7515243902439025}
- {id: 3, label: HEAD, length: 0.06240785272416089, volume: 0.1184732824427481, height: 0.9077743902439025}
- {id: 4, label: LEG_B, length: 0.2332397229795185, volume: 0.24295165394402038, height: 0.4124661246612466}
- {id: 5, label: LOWBODY, length: 0.05117816757500327, volume: 0.10055979643765904,
  height: 0.646341463414634}
- {id: 6, label: LEG_A, length: 0.2570346868257022, volume: 0.24071246819338424, height: 0.2764227642276423}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
