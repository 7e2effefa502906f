id: syn-1441
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.024229770936109642, volume: 0.00322061191626409,
  height: 0.7359307359307359}
- {id: 1, label: ARM_B, length: 0.1670418320704042, volume: 0.09742351046698873, height: 0.8122294372294372}
- {id: 2, label: LEG_B, length: 0.23520913775081673, volume: 0.24074074074074073,
  height: 0.2631857937980387}
- {id: 3, label: BODY, length: 0.08188452747960519, volume: 0.21712292002147074, height: 0.6825396825396826}
- {id: 4, label: HEAD, length: 0.06856401608335078, volume: 0.11366076221148684, height: 0.908225108225108}
- {id: 5, label: LEG_A, length: 0.23179911267319966, volume: 0.23027375201288244,
  height: 0.2631857937980387}
- {id: 6, label: ARM_A, length: 0.16704183207040418, volume: 0.0943370907139023, height: 0.8122294372294372}
- {id: 7, label: UNLABELED, length: 0.02422977093610967, volume: 0.00322061191626409,
  height: 0.7359307359307359}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
