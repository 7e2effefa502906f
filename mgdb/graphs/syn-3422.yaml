id: syn-3422
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.016911475467246306, volume: 0.0004044606228693592,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.021193680957180588, volume: 0.0008089212457387184,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.2058160471462428, volume: 0.10625758363667881, height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.21974892783980662, volume: 0.2713352978563587, height: 0.21830832789736893}
- {id: 4, label: BODY, length: 0.05773941928295431, volume: 0.13953891488992892, height: 0.5208991921320689}
- {id: 5, label: HEAD, length: 0.08955733513005651, volume: 0.12041370543710637, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.2196188931058698, volume: 0.25492575258565897, height: 0.2142777592159483}
- {id: 7, label: ARM_A, length: 0.169414221070643, volume: 0.10631536372566014, height: 0.5956542276806802}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
