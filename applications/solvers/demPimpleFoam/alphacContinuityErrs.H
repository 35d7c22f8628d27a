// Continuity error of the fraction-weighted equation, in the usual format
{
    const volScalarField contErr(fvc::ddt(alphac) + fvc::div(alphaPhic));

    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
