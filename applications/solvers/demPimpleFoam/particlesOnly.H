// coupling none: the particles only; no fluid field is read or solved
Info<< "\nCoupling none: DEM only\n" << nl << "Starting time loop\n" << endl;
while (runTime.loop())
{
    Info<< "Time = " << runTime.timeName() << nl << endl;
    cloudPtr->evolve();
    runTime.write();
    if (runTime.writeTime())
    {
        cloudPtr->write();
    }
    runTime.printExecutionTime(Info);
}
Info<< "End\n" << endl;
