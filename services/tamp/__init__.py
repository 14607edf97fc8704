"""tamp: Pick / DropAbove / Release / GoHome / LookAway / LookBack: grasp synthesis, pinocchio IK, OMPL plans."""
