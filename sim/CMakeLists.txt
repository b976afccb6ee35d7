# rigidcal::sim (being written): the simulated cell.
